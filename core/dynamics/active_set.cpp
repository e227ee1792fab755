#include "dynamics/active_set.hpp"

#include "model/validation.hpp"

namespace catenaria::dynamics {

void ActiveSetSolver::reset(Solve solve, int size, double scale) {
    m_solve = std::move(solve);
    m_size = size;
    m_scale = scale;
    m_cache.clear();
}

const Vector& ActiveSetSolver::z(const NonlinearElement& e, int i) {
    if (e.cacheKey >= 0) {
        auto it = m_cache.find(e.cacheKey);
        if (it != m_cache.end())
            return it->second;
        if (m_cache.size() > 512)
            m_cache.clear();  // bounded memory on long lines
    }
    Vector v = Vector::Zero(m_size);
    e.b.addTo(v, 1.0);
    m_solve(v);
    ++m_solves;
    if (e.cacheKey >= 0)
        return m_cache.emplace(e.cacheKey, std::move(v)).first->second;
    if (static_cast<int>(m_scratch.size()) <= i)
        m_scratch.resize(i + 1);
    m_scratch[i] = std::move(v);
    return m_scratch[i];
}

void ActiveSetSolver::solve(const std::vector<NonlinearElement>& el, Vector& u,
                            std::vector<char>& active, std::vector<double>& x) {
    const int n = static_cast<int>(el.size());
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
    std::vector<const Vector*> zs;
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
                const double g = m_scale * el[i].b.dot(*zs[b]);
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
                si -= m_scale * xa[b] * el[i].b.dot(*zs[b]);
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
                u.noalias() -= (m_scale * xa[b]) * *zs[b];
            return;
        }
    }
    throw RunError("the contact/dropper active-set iteration did not settle in 100 rounds.");
}

}  // namespace catenaria::dynamics
