#include "nonlinear/active_set.hpp"

#include <algorithm>
#include <cmath>

#include "model/validation.hpp"

namespace catenaria::dynamics {

// The arithmetic here stays in the baseline instruction set on purpose (no target clones, so no
// contraction into fused multiply-adds): each sum is formed in the same order as the plain
// summed-window iteration it replaced, so the results are the same bit for bit.

namespace {

// Local columns only for thin bands (the factorization is O(n·w²); catenaries have w ≈ 7).
constexpr int kLocalBandwidth = 32;
// A row counts as decayed below this fraction of the column's largest entry; 1000× below the
// cut at which a column's window ends, so the rows left out cannot move that window.
constexpr double kDecayed = 1e-21;
constexpr double kCut = 1e-18;

}  // namespace

void ActiveSetSolver::reset(Solve solve, int size, double scale) {
    m_solve = std::move(solve);
    m_size = size;
    m_scale = scale;
    m_local = false;
    m_band = linalg::BandedLdlt();
    m_localColumns = 0;
    m_work.setZero(size);  // kept zero between columns
    m_columnSlot.assign(size, -1);
    m_columns.clear();
    m_fixed.clear();
    m_moving.clear();
    m_keys.clear();
    m_ptr.clear();
}

void ActiveSetSolver::reset(Solve solve, const Eigen::SparseMatrix<double>& a, double scale) {
    reset(std::move(solve), static_cast<int>(a.rows()), scale);
    m_local = linalg::BandedLdlt::bandwidthOf(a) <= kLocalBandwidth && m_band.factorize(a);
    if (!m_local)
        m_band = linalg::BandedLdlt();
}

bool ActiveSetSolver::localColumn(int k, int& lo, int& hi) {
    const int n = m_size, w = m_band.bandwidth();
    const double* l = m_band.lower().data();
    const double* invD = m_band.inverseDiagonal().data();
    double* x = m_work.data();
    // Farther than this either way and the column is taken as not decaying.
    const int reach = std::max(n / 8, 256);
    // Forward, y = L⁻¹eₖ: row i needs rows i − w … i − 1 only, so once w consecutive rows are
    // decayed, so is the rest (the recurrence of a decaying column does not grow again).
    x[k] = 1.0;
    double top = 1.0;
    int i = k + 1;
    for (int quiet = 0; i < n && quiet < w; ++i) {
        if (i - k > reach) {
            std::fill(x + k, x + i, 0.0);
            return false;
        }
        const double* li = l + static_cast<std::size_t>(i) * w;
        double s = 0.0;
        for (int j = std::max(k, i - w); j < i; ++j)
            s -= li[j - i + w] * x[j];
        x[i] = s;
        top = std::max(top, std::abs(s));
        quiet = std::abs(s) <= kDecayed * top ? quiet + 1 : 0;
    }
    hi = i - 1;
    for (int r = k; r <= hi; ++r)
        x[r] *= invD[r];
    // Backward, x = L⁻ᵀ(D⁻¹y), row by row from hi up: row r is final when reached and is then
    // pushed into rows r − w … r − 1. Below k the recurrence has no source: w consecutive
    // decayed rows there end it.
    top = 0.0;
    int r = hi;
    for (int quiet = 0; r >= 0; --r) {
        if (k - r > reach) {
            std::fill(x + std::max(0, r - w), x + hi + 1, 0.0);
            return false;
        }
        const double v = x[r];
        top = std::max(top, std::abs(v));
        if (r < k) {
            quiet = std::abs(v) <= kDecayed * top ? quiet + 1 : 0;
            if (quiet == w)
                break;
        }
        const double* lr = l + static_cast<std::size_t>(r) * w;
        for (int j = std::max(0, r - w); j < r; ++j)
            x[j] -= lr[j - r + w] * v;
    }
    lo = std::max(r, 0);
    // The pushes below lo come from decayed rows only: dropped (m_work is kept zero).
    std::fill(x + std::max(0, lo - w), x + lo, 0.0);
    return true;
}

const ActiveSetSolver::Column& ActiveSetSolver::column(int dof) {
    if (static_cast<int>(m_columnSlot.size()) != m_size)
        m_columnSlot.assign(m_size, -1);
    const int slot = m_columnSlot[dof];
    if (slot >= 0)
        return m_columns[slot];
    int from = 0, to = m_size - 1;  // the rows of m_work that may be non-zero
    if (m_local && localColumn(dof, from, to)) {
        ++m_localColumns;
    } else {
        // The full solve: A's columns do not decay (or no A was given). Once a column has not
        // decayed, none is tried locally again for this matrix.
        m_local = false;
        from = 0;
        to = m_size - 1;
        m_work[dof] = 1.0;
        m_solve(m_work);
        ++m_solves;
    }
    const double* x = m_work.data();
    double top = 0.0;
    for (int i = from; i <= to; ++i)
        top = std::max(top, std::abs(x[i]));
    const double cut = kCut * top;
    int lo = dof, hi = dof;
    for (int i = from; i <= to; ++i)
        if (std::abs(x[i]) > cut) {
            lo = std::min(lo, i);
            break;
        }
    for (int i = to; i >= from; --i)
        if (std::abs(x[i]) > cut) {
            hi = std::max(hi, i);
            break;
        }
    Column c;
    c.start = lo;
    c.values.assign(x + lo, x + hi + 1);
    std::fill(m_work.data() + from, m_work.data() + to + 1, 0.0);
    m_columnSlot[dof] = static_cast<int>(m_columns.size());
    m_columns.push_back(std::move(c));
    return m_columns.back();
}

Vector ActiveSetSolver::influenceColumn(int dof) {
    const Column& c = column(dof);
    Vector out = Vector::Zero(m_size);
    std::copy(c.values.begin(), c.values.end(), out.data() + c.start);
    return out;
}

void ActiveSetSolver::build(const SparseVector& b, bool summed, Influence& out) {
    out.index = b.index;
    out.summed = summed;
    const int k = static_cast<int>(b.index.size());
    for (int d : b.index)
        column(d);  // all first: m_columns may grow, references below stay valid
    // The columns' windows merged where they overlap: every DOF lies in at most one segment,
    // and every column that reaches it belongs to that segment.
    std::vector<int>& order = m_order;
    order.resize(k);
    for (int e = 0; e < k; ++e)
        order[e] = e;
    auto col = [&](int e) -> const Column& { return m_columns[m_columnSlot[b.index[e]]]; };
    std::sort(order.begin(), order.end(),
              [&](int x, int y) { return col(x).start < col(y).start; });
    std::size_t used = 0;
    for (int a = 0; a < k;) {
        int lo = col(order[a]).start;
        int hi = lo + static_cast<int>(col(order[a]).values.size());
        int z = a + 1;
        while (z < k && col(order[z]).start < hi) {
            hi = std::max(hi, col(order[z]).start + static_cast<int>(col(order[z]).values.size()));
            ++z;
        }
        if (out.segments.size() <= used)
            out.segments.emplace_back();
        Segment& s = out.segments[used++];
        s.start = lo;
        s.rows = hi - lo;
        s.cols.assign(order.begin() + a, order.begin() + z);
        std::sort(s.cols.begin(), s.cols.end());
        const int w = summed ? 1 : static_cast<int>(s.cols.size());
        s.data.assign(static_cast<std::size_t>(s.rows) * w, 0.0);
        for (int j = 0; j < static_cast<int>(s.cols.size()); ++j) {
            const Column& c = col(s.cols[j]);
            const int off = c.start - lo;
            const int len = static_cast<int>(c.values.size());
            if (summed) {
                const double coef = b.value[s.cols[j]];
                for (int r = 0; r < len; ++r)
                    s.data[off + r] += coef * c.values[r];
            } else {
                for (int r = 0; r < len; ++r)
                    s.data[static_cast<std::size_t>(off + r) * w + j] = c.values[r];
            }
        }
        a = z;
    }
    out.segments.resize(used);
}

const ActiveSetSolver::Influence& ActiveSetSolver::influence(const NonlinearElement& e, int i) {
    if (e.cacheKey >= 0) {
        auto it = m_fixed.find(e.cacheKey);
        if (it != m_fixed.end())
            return it->second;
        Influence z;
        build(e.b, true, z);
        return m_fixed.emplace(e.cacheKey, std::move(z)).first->second;
    }
    Influence& z = m_moving[i];
    if (z.summed || z.index != e.b.index || z.segments.empty())
        build(e.b, false, z);
    return z;
}

double ActiveSetSolver::valueAt(const Influence& z, const std::vector<double>& coef, int dof) {
    for (const Segment& s : z.segments) {
        const int r = dof - s.start;
        if (r < 0 || r >= s.rows)
            continue;
        if (z.summed)
            return s.data[r];
        const int w = static_cast<int>(s.cols.size());
        const double* row = s.data.data() + static_cast<std::size_t>(r) * w;
        double acc = 0.0;
        for (int j = 0; j < w; ++j)
            acc += coef[s.cols[j]] * row[j];
        return acc;
    }
    return 0.0;
}

double ActiveSetSolver::dot(const Influence& z, const std::vector<double>& coef,
                            const SparseVector& b) {
    double s = 0.0;
    for (std::size_t k = 0; k < b.index.size(); ++k) {
        const int d = b.index[k];
        for (const Segment& g : z.segments)
            if (d >= g.start && d < g.start + g.rows) {
                s += b.value[k] * valueAt(z, coef, d);
                break;
            }
    }
    return s;
}

void ActiveSetSolver::addTo(const Influence& z, const std::vector<double>& coef, double a,
                            Vector& u) {
    for (const Segment& s : z.segments) {
        double* out = u.data() + s.start;
        if (z.summed) {
            for (int r = 0; r < s.rows; ++r)
                out[r] += a * s.data[r];
            continue;
        }
        const int w = static_cast<int>(s.cols.size());
        for (int r = 0; r < s.rows; ++r) {
            const double* row = s.data.data() + static_cast<std::size_t>(r) * w;
            double acc = 0.0;
            for (int j = 0; j < w; ++j)
                acc += coef[s.cols[j]] * row[j];
            out[r] += a * acc;
        }
    }
}

void ActiveSetSolver::prepareLayout(const std::vector<NonlinearElement>& el) {
    const int n = static_cast<int>(el.size());
    bool same = static_cast<int>(m_keys.size()) == n;
    for (int i = 0; same && i < n; ++i)
        same = m_keys[i] == el[i].cacheKey;
    if (same && !m_ptr.empty())
        return;
    // The fixed elements' b flat (they never change under their key); the others are read
    // from the element each call.
    m_keys.resize(n);
    m_ptr.assign(n + 1, 0);
    m_idx.clear();
    m_val.clear();
    m_byDof.clear();
    m_movingElements.clear();
    for (int i = 0; i < n; ++i) {
        m_keys[i] = el[i].cacheKey;
        if (el[i].cacheKey >= 0) {
            for (std::size_t k = 0; k < el[i].b.index.size(); ++k) {
                m_idx.push_back(el[i].b.index[k]);
                m_val.push_back(el[i].b.value[k]);
                m_byDof.emplace_back(el[i].b.index[k], i);
            }
        } else {
            m_movingElements.push_back(i);
        }
        m_ptr[i + 1] = static_cast<int>(m_idx.size());
    }
    std::sort(m_byDof.begin(), m_byDof.end());
    m_stamp.assign(n, 0);
    m_stampNow = 0;
}

void ActiveSetSolver::solve(const std::vector<NonlinearElement>& el, Vector& u,
                            std::vector<char>& active, std::vector<double>& x) {
    const int n = static_cast<int>(el.size());
    // Bounded memory on long lines; only here, so no column is dropped while in use below.
    if (m_columns.size() > 4096) {
        m_columns.clear();
        m_columnSlot.assign(m_size, -1);
        m_fixed.clear();
    }
    prepareLayout(el);
    if (static_cast<int>(m_moving.size()) < n)
        m_moving.resize(n);  // before any reference into it is taken
    active.resize(n, 0);
    x.assign(n, 0.0);
    m_sLin.resize(n);
    m_linWants.resize(n);
    for (int i = 0; i < n; ++i) {
        double s = 0.0;
        if (m_keys[i] >= 0) {
            for (int k = m_ptr[i]; k < m_ptr[i + 1]; ++k)
                s += m_val[k] * u[m_idx[k]];
        } else {
            s = el[i].b.dot(u);
        }
        m_sLin[i] = s;
        const ScalarLaw& l = el[i].law;
        // Start from the previous set plus every element its linear prediction makes active.
        if (l.kind == LawKind::Dropper ? l.offset + l.stiffness * s < 0.0 : s > l.offset)
            active[i] = 1;
        // Would the check below switch it on with no correction reaching it?
        m_linWants[i] =
            l.kind == LawKind::Dropper ? l.offset + l.stiffness * s < -1e-12 : s > l.offset + 1e-15;
    }
    m_iterations = 0;
    for (int iter = 0; iter < 100; ++iter) {
        ++m_iterations;
        m_set.clear();
        m_zs.clear();
        m_coefs.clear();
        for (int i = 0; i < n; ++i)
            if (active[i])
                m_set.push_back(i);
        const int m = static_cast<int>(m_set.size());
        for (int a = 0; a < m; ++a) {
            m_zs.push_back(&influence(el[m_set[a]], m_set[a]));
            m_coefs.push_back(&el[m_set[a]].b.value);
        }
        m_h.setZero(m, m);
        m_rhs.resize(m);
        for (int a = 0; a < m; ++a) {
            const int i = m_set[a];
            const ScalarLaw& l = el[i].law;
            for (int b = 0; b < m; ++b) {
                const double g = m_scale * dot(*m_zs[b], *m_coefs[b], el[i].b);
                switch (l.kind) {
                    case LawKind::Dropper:
                        m_h(a, b) = -l.stiffness * g;
                        break;
                    case LawKind::Penalty:
                        m_h(a, b) = l.stiffness * g;
                        break;
                    case LawKind::Lagrange:
                        m_h(a, b) = g;
                        break;
                }
            }
            switch (l.kind) {
                case LawKind::Dropper:
                    m_h(a, a) += 1.0;
                    m_rhs[a] = -l.offset - l.stiffness * m_sLin[i];
                    break;
                case LawKind::Penalty:
                    m_h(a, a) += 1.0;
                    m_rhs[a] = l.stiffness * (m_sLin[i] - l.offset);
                    break;
                case LawKind::Lagrange:
                    m_rhs[a] = m_sLin[i] - l.offset;
                    break;
            }
        }
        if (m > 0) {
            m_lu.compute(m_h);
            m_xa = m_lu.solve(m_rhs);
        } else {
            m_xa.resize(0);
        }
        std::fill(x.begin(), x.end(), 0.0);
        for (int a = 0; a < m; ++a)
            x[m_set[a]] = m_xa[a];
        // The elements whose state may change: the active ones, the moving ones, those the
        // linear prediction alone switches on, and those an active correction reaches. Any
        // other has sᵢ = sᵢ,lin, is inactive and stays so.
        ++m_stampNow;
        m_candidates.clear();
        auto consider = [&](int i) {
            if (m_stamp[i] != m_stampNow) {
                m_stamp[i] = m_stampNow;
                m_candidates.push_back(i);
            }
        };
        for (int i : m_set)
            consider(i);
        for (int i : m_movingElements)
            consider(i);
        for (int i = 0; i < n; ++i)
            if (m_linWants[i])
                consider(i);
        for (const Influence* z : m_zs)
            for (const Segment& s : z->segments) {
                auto it =
                    std::lower_bound(m_byDof.begin(), m_byDof.end(), std::make_pair(s.start, -1));
                for (; it != m_byDof.end() && it->first < s.start + s.rows; ++it)
                    consider(it->second);
            }
        bool changed = false;
        for (int i : m_candidates) {
            double si = m_sLin[i];
            for (int b = 0; b < m; ++b)
                si -= m_scale * m_xa[b] * dot(*m_zs[b], *m_coefs[b], el[i].b);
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
                addTo(*m_zs[b], *m_coefs[b], -m_scale * m_xa[b], u);
            return;
        }
    }
    throw RunError("the contact/dropper active-set iteration did not settle in 100 rounds.");
}

}  // namespace catenaria::dynamics
