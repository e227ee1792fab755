#include "nonlinear/active_set.hpp"

#include <cmath>

#include "model/validation.hpp"

namespace catenaria::dynamics {

void ActiveSetSolver::reset(Solve solve, int size, double scale) {
    m_solve = std::move(solve);
    m_size = size;
    m_scale = scale;
    m_columns.clear();
    m_elements.clear();
}

const Window& ActiveSetSolver::column(int dof) {
    auto it = m_columns.find(dof);
    if (it != m_columns.end())
        return it->second;
    m_work.setZero(m_size);
    m_work[dof] = 1.0;
    m_solve(m_work);
    ++m_solves;
    const double cut = 1e-18 * m_work.cwiseAbs().maxCoeff();
    int lo = dof, hi = dof;
    for (int i = 0; i < m_size; ++i)
        if (std::abs(m_work[i]) > cut) {
            lo = std::min(lo, i);
            break;
        }
    for (int i = m_size - 1; i >= 0; --i)
        if (std::abs(m_work[i]) > cut) {
            hi = std::max(hi, i);
            break;
        }
    Window w;
    w.start = lo;
    w.values = m_work.segment(lo, hi - lo + 1);
    return m_columns.emplace(dof, std::move(w)).first->second;
}

void ActiveSetSolver::combine(const SparseVector& b, Window& out) {
    int lo = m_size, hi = -1;
    for (int d : b.index) {
        const Window& c = column(d);
        lo = std::min(lo, c.start);
        hi = std::max(hi, c.start + static_cast<int>(c.values.size()) - 1);
    }
    out.start = hi < 0 ? 0 : lo;
    out.values.setZero(hi < 0 ? 0 : hi - lo + 1);
    for (std::size_t k = 0; k < b.index.size(); ++k) {
        const Window& c = column(b.index[k]);
        out.values.segment(c.start - lo, c.values.size()).noalias() += b.value[k] * c.values;
    }
}

const Window& ActiveSetSolver::z(const NonlinearElement& e, int i) {
    if (e.cacheKey >= 0) {
        auto it = m_elements.find(e.cacheKey);
        if (it != m_elements.end())
            return it->second;
        Window w;
        combine(e.b, w);
        return m_elements.emplace(e.cacheKey, std::move(w)).first->second;
    }
    if (static_cast<int>(m_scratch.size()) <= i)
        m_scratch.resize(i + 1);
    combine(e.b, m_scratch[i]);
    return m_scratch[i];
}

void ActiveSetSolver::solve(const std::vector<NonlinearElement>& el, Vector& u,
                            std::vector<char>& active, std::vector<double>& x) {
    const int n = static_cast<int>(el.size());
    // Bounded memory on long lines; only here, so no window is dropped while in use below.
    if (m_columns.size() > 4096) {
        m_columns.clear();
        m_elements.clear();
    }
    if (static_cast<int>(m_scratch.size()) < n)
        m_scratch.resize(n);  // no reallocation later
    active.resize(n, 0);
    x.assign(n, 0.0);
    std::vector<double> sLin(n), s(n);
    for (int i = 0; i < n; ++i)
        sLin[i] = el[i].b.dot(u);
    // Start from the previous set plus every element its linear prediction makes active.
    for (int i = 0; i < n; ++i) {
        const ScalarLaw& l = el[i].law;
        if (l.kind == LawKind::Dropper ? l.offset + l.stiffness * sLin[i] < 0.0
                                       : sLin[i] > l.offset)
            active[i] = 1;
    }
    std::vector<int> set;
    std::vector<const Window*> zs;
    Eigen::MatrixXd h;
    Eigen::VectorXd rhs;
    m_iterations = 0;
    for (int iter = 0; iter < 100; ++iter) {
        ++m_iterations;
        set.clear();
        zs.clear();
        for (int i = 0; i < n; ++i)
            if (active[i])
                set.push_back(i);
        const int m = static_cast<int>(set.size());
        for (int a = 0; a < m; ++a)
            zs.push_back(&z(el[set[a]], set[a]));
        h.setZero(m, m);
        rhs.resize(m);
        for (int a = 0; a < m; ++a) {
            const int i = set[a];
            const ScalarLaw& l = el[i].law;
            for (int b = 0; b < m; ++b) {
                const double g = m_scale * zs[b]->dot(el[i].b);
                switch (l.kind) {
                    case LawKind::Dropper:
                        h(a, b) = -l.stiffness * g;
                        break;
                    case LawKind::Penalty:
                        h(a, b) = l.stiffness * g;
                        break;
                    case LawKind::Lagrange:
                        h(a, b) = g;
                        break;
                }
            }
            switch (l.kind) {
                case LawKind::Dropper:
                    h(a, a) += 1.0;
                    rhs[a] = -l.offset - l.stiffness * sLin[i];
                    break;
                case LawKind::Penalty:
                    h(a, a) += 1.0;
                    rhs[a] = l.stiffness * (sLin[i] - l.offset);
                    break;
                case LawKind::Lagrange:
                    rhs[a] = sLin[i] - l.offset;
                    break;
            }
        }
        const Eigen::VectorXd xa =
            m > 0 ? Eigen::VectorXd(h.partialPivLu().solve(rhs)) : Eigen::VectorXd();
        std::fill(x.begin(), x.end(), 0.0);
        for (int a = 0; a < m; ++a)
            x[set[a]] = xa[a];
        bool changed = false;
        for (int i = 0; i < n; ++i) {
            double si = sLin[i];
            for (int b = 0; b < m; ++b)
                si -= m_scale * xa[b] * zs[b]->dot(el[i].b);
            s[i] = si;
            const ScalarLaw& l = el[i].law;
            bool want;
            if (active[i])
                want = x[i] > 0.0;
            else
                want = l.kind == LawKind::Dropper ? l.offset + l.stiffness * si < -1e-12
                                                  : si > l.offset + 1e-15;
            if (want != static_cast<bool>(active[i])) {
                active[i] = want;
                changed = true;
            }
        }
        if (!changed) {
            for (int b = 0; b < m; ++b)
                zs[b]->addTo(u, -m_scale * xa[b]);
            return;
        }
    }
    throw RunError("the contact/dropper active-set iteration did not settle in 100 rounds.");
}

}  // namespace catenaria::dynamics
