#include "dynamics/step_kernels.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>

#include "linalg/simd.hpp"

namespace catenaria::dynamics {
namespace {

using linalg::Vec4;

inline const Vec4& at(const double* p) {
    return *reinterpret_cast<const Vec4*>(p);
}
inline Vec4& at(double* p) {
    return *reinterpret_cast<Vec4*>(p);
}

// y = f + A x over rows [lo, hi) where every x[i ± d] exists (the interior); f and y hold row i at
// [i − base], x at [i]. G groups of four
// rows are in flight at once: each row's sum is one dependent chain of 2·nd − 1 multiply-adds,
// so a single group would wait on the adder's latency; G independent chains keep the units busy
// (the order of the terms within a row is unchanged, so every row's result is too).
template <int G>
[[gnu::always_inline]] inline void diagonalsRows(const double* diag, int stride, const int* offset,
                                                 int nd, const double* f, const double* x,
                                                 double* y, int i, int base) {
    Vec4 acc[G];
#pragma GCC unroll 8
    for (int g = 0; g < G; ++g)
        acc[g] = at(f + i - base + 4 * g) + at(diag + i + 4 * g) * at(x + i + 4 * g);
    for (int k = 1; k < nd; ++k) {
        const double* dk = diag + static_cast<std::size_t>(k) * stride;
        const int d = offset[k];
#pragma GCC unroll 8
        for (int g = 0; g < G; ++g) {
            const int r = i + 4 * g;
            acc[g] += at(dk + r) * at(x + r + d) + at(dk + r - d) * at(x + r - d);
        }
    }
#pragma GCC unroll 8
    for (int g = 0; g < G; ++g)
        at(y + i - base + 4 * g) = acc[g];
}

// The same for 32 rows whose diagonals repeat with period four (SymmetricDiagonals): the values
// of rows i … i + 3 serve all eight groups, so the diagonals are read once instead of eight
// times. Each row's terms are the same values in the same order as diagonalsRows<8>.
template <int ND>
[[gnu::always_inline]] inline void periodicRows(const double* diag, int stride, const int* offset,
                                                const double* f, const double* x, double* y, int i,
                                                int base) {
    Vec4 up[ND], down[ND];
    int d[ND];
#pragma GCC unroll 8
    for (int k = 0; k < ND; ++k) {
        const double* dk = diag + static_cast<std::size_t>(k) * stride;
        d[k] = offset[k];
        up[k] = at(dk + i);
        down[k] = at(dk + i - d[k]);
    }
#pragma GCC unroll 8
    for (int g = 0; g < 8; ++g) {
        const int r = i + 4 * g;
        Vec4 acc = at(f + r - base) + up[0] * at(x + r);
#pragma GCC unroll 8
        for (int k = 1; k < ND; ++k)
            acc += up[k] * at(x + r + d[k]) + down[k] * at(x + r - d[k]);
        at(y + r - base) = acc;
    }
}

CATENARIA_SIMD_CLONES
void diagonalsInterior(const double* diag, int stride, const int* offset, int nd, const double* f,
                       const double* x, double* y, int lo, int hi, int base, const int* changed) {
    int i = lo;
    for (; i + 32 <= hi; i += 32) {
        // Rows i + 4 … i + 31 repeat the four above them: the block's diagonals are periodic.
        if (changed && changed[i + 32] == changed[i + 4]) {
            switch (nd) {
                case 4:
                    periodicRows<4>(diag, stride, offset, f, x, y, i, base);
                    continue;
                case 5:
                    periodicRows<5>(diag, stride, offset, f, x, y, i, base);
                    continue;
                case 6:
                    periodicRows<6>(diag, stride, offset, f, x, y, i, base);
                    continue;
                default:
                    break;
            }
        }
        diagonalsRows<8>(diag, stride, offset, nd, f, x, y, i, base);
    }
    for (; i + 4 <= hi; i += 4)
        diagonalsRows<1>(diag, stride, offset, nd, f, x, y, i, base);
    for (; i < hi; ++i) {
        double acc = f[i - base] + diag[i] * x[i];
        for (int k = 1; k < nd; ++k) {
            const double* dk = diag + static_cast<std::size_t>(k) * stride;
            const int d = offset[k];
            acc += dk[i] * x[i + d] + dk[i - d] * x[i - d];
        }
        y[i - base] = acc;
    }
}

CATENARIA_SIMD_CLONES
void predictors(const double* cs, const double* __restrict u, const double* __restrict v,
                const double* __restrict a, const double* __restrict pq, double* __restrict p,
                double* __restrict q, int n) {
    // The coefficients in locals: read through a pointer that might alias p or q, they would be
    // reloaded every row and the loop would not vectorize.
    const double c0 = cs[0], c1 = cs[1], c2 = cs[2], c3 = cs[3], c4 = cs[4], c5 = cs[5];
    for (int i = 0; i < n; ++i) {
        const double qi = c3 * u[i] + c4 * v[i] + c5 * a[i];
        q[i] = qi;
        p[i] = c0 * u[i] + c1 * v[i] + c2 * a[i] + pq[i] * qi;
    }
}

CATENARIA_SIMD_CLONES
void predictorsConstant(const double* cs, const double* __restrict u, const double* __restrict v,
                        const double* __restrict a, double pq, double* __restrict p,
                        double* __restrict q, int n) {
    const double c0 = cs[0], c1 = cs[1], c2 = cs[2], c3 = cs[3], c4 = cs[4], c5 = cs[5];
    for (int i = 0; i < n; ++i) {
        const double qi = c3 * u[i] + c4 * v[i] + c5 * a[i];
        q[i] = qi;
        p[i] = c0 * u[i] + c1 * v[i] + c2 * a[i] + pq * qi;
    }
}

CATENARIA_SIMD_CLONES
void updateLoop(double c0, double c1, double c2, double dt, double gamma,
                const double* __restrict u1, const double* __restrict u, double* __restrict v,
                double* __restrict a, int n) {
    const double g0 = dt * (1.0 - gamma), g1 = dt * gamma;
    for (int i = 0; i < n; ++i) {
        const double an = c0 * (u1[i] - u[i]) - c1 * v[i] - c2 * a[i];
        v[i] += g0 * a[i] + g1 * an;
        a[i] = an;
    }
}

CATENARIA_SIMD_CLONES
void shiftedSum(const double* __restrict u, const double* __restrict beta,
                const double* __restrict v, double* __restrict w, int n) {
    for (int i = 0; i < n; ++i)
        w[i] = u[i] + beta[i] * v[i];
}

CATENARIA_SIMD_CLONES
void difference(const double* __restrict f, const double* __restrict g, double* __restrict out,
                int n) {
    for (int i = 0; i < n; ++i)
        out[i] = f[i] - g[i];
}

CATENARIA_SIMD_CLONES
void leapfrogUpdate(const double* __restrict r, const double* __restrict invM,
                    const double* __restrict alpha, double dt, double* __restrict u,
                    double* __restrict v, double* __restrict a, int n) {
    for (int i = 0; i < n; ++i) {
        const double ai = r[i] * invM[i] - alpha[i] * v[i];
        a[i] = ai;
        const double vi = v[i] + dt * ai;
        v[i] = vi;
        u[i] += dt * vi;
    }
}

}  // namespace

SymmetricDiagonals::SymmetricDiagonals(const Eigen::SparseMatrix<double>& a)
    : m_n(static_cast<int>(a.rows())) {
    // Non-zeros per diagonal d ≥ 0, from the lower triangle (always stored).
    std::vector<int> count(m_n, 0);
    for (int c = 0; c < a.outerSize(); ++c)
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it)
            if (it.value() != 0.0 && it.row() >= c)
                ++count[static_cast<int>(it.row()) - c];
    // A diagonal with only a few entries (the mass has one at offset 2 where two wires' nodes
    // meet) would cost a full pass for them: those are kept as entries.
    const int few = std::max(8, m_n / 64);
    m_offset = {0};
    std::vector<char> sparse(m_n, 0);
    for (int d = 1; d < m_n; ++d)
        if (count[d] > few) {
            m_offset.push_back(d);
            m_w = d;
        } else if (count[d] > 0) {
            sparse[d] = 1;
        }
    const std::size_t stride = static_cast<std::size_t>(m_n) + 2 * m_w;
    m_diag.assign(stride * m_offset.size(), 0.0);
    std::vector<int> slot(m_w + 1, -1);
    for (std::size_t k = 0; k < m_offset.size(); ++k)
        slot[m_offset[k]] = static_cast<int>(k);
    // The lower triangle: A(c + d, c) = A(c, c + d) goes to diagonal d at row c.
    for (int c = 0; c < a.outerSize(); ++c)
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
            const int d = static_cast<int>(it.row()) - c;
            if (d < 0 || it.value() == 0.0)  // stored zeros may lie off every used diagonal
                continue;
            if (sparse[d]) {
                m_entries.push_back({c + d, c, it.value()});
                m_entries.push_back({c, c + d, it.value()});
            } else {
                m_diag[static_cast<std::size_t>(slot[d]) * stride + m_w + c] = it.value();
            }
        }
    std::stable_sort(m_entries.begin(), m_entries.end(),
                     [](const Entry& x, const Entry& y) { return x.row < y.row; });
    // Which rows repeat the row four above them, bit for bit (−0 and +0 differ here).
    auto bits = [&](std::size_t k, int r) {
        return std::bit_cast<std::uint64_t>(m_diag[k * stride + m_w + r]);
    };
    m_changed.assign(m_n + 1, 0);
    for (int r = 0; r < m_n; ++r) {
        bool same = r >= 4 + m_w;
        for (std::size_t k = 0; same && k < m_offset.size(); ++k) {
            const int d = m_offset[k];
            same = bits(k, r) == bits(k, r - 4) && bits(k, r - d) == bits(k, r - d - 4);
        }
        m_changed[r + 1] = m_changed[r] + (same ? 0 : 1);
    }
}

void SymmetricDiagonals::multiplyAdd(const Eigen::VectorXd& f, const Eigen::VectorXd& x,
                                     Eigen::VectorXd& y) const {
    y.resize(m_n);
    multiplyAddRows(f.data(), x.data(), y.data(), 0, m_n);
}

void SymmetricDiagonals::multiplyAddRows(const double* f, const double* x, double* y, int lo,
                                         int hi) const {
    const int stride = m_n + 2 * m_w;
    const double* diag = m_diag.data() + m_w;  // row 0 of diagonal 0
    const int nd = static_cast<int>(m_offset.size());
    auto edge = [&](int i) {
        double acc = f[i - lo] + diag[i] * x[i];
        for (int k = 1; k < nd; ++k) {
            const double* dk = diag + static_cast<std::size_t>(k) * stride;
            const int d = m_offset[k];
            if (i + d < m_n)
                acc += dk[i] * x[i + d];
            if (i - d >= 0)
                acc += dk[i - d] * x[i - d];
        }
        y[i - lo] = acc;
    };
    // Rows [0, w) and [n − w, n) lack some neighbours: the edge loop there.
    const int inLo = std::max(lo, std::min(m_w, m_n));
    const int inHi = std::max(inLo, std::min(hi, m_n - m_w));
    for (int i = lo; i < std::min(hi, inLo); ++i)
        edge(i);
    if (inLo < inHi)
        diagonalsInterior(diag, stride, m_offset.data(), nd, f, x, y, inLo, inHi, lo,
                          m_changed.data());
    for (int i = std::max(lo, inHi); i < hi; ++i)
        edge(i);
    auto e = std::lower_bound(m_entries.begin(), m_entries.end(), lo,
                              [](const Entry& x, int row) { return x.row < row; });
    for (; e != m_entries.end() && e->row < hi; ++e)
        y[e->row - lo] += e->value * x[e->col];
}

SparseEntries::SparseEntries(const Eigen::SparseMatrix<double>& a) {
    for (int c = 0; c < a.outerSize(); ++c)
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it)
            if (it.value() != 0.0) {
                row.push_back(static_cast<int>(it.row()));
                col.push_back(c);
                value.push_back(it.value());
            }
}

void SparseEntries::multiplyAdd(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
    for (std::size_t k = 0; k < value.size(); ++k)
        y[row[k]] += value[k] * x[col[k]];
}

void newmarkPredictors(const double c[6], const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                       const Eigen::VectorXd& a, const Eigen::VectorXd& pq, Eigen::VectorXd& p,
                       Eigen::VectorXd& q) {
    const int n = static_cast<int>(u.size());
    p.resize(n);
    q.resize(n);
    predictors(c, u.data(), v.data(), a.data(), pq.data(), p.data(), q.data(), n);
}

Runs::Runs(const Eigen::VectorXd& x) {
    const int n = static_cast<int>(x.size());
    for (int i = 0; i < n; ++i)
        if (i == 0 ||
            std::bit_cast<std::uint64_t>(x[i]) != std::bit_cast<std::uint64_t>(x[i - 1])) {
            start.push_back(i);
            value.push_back(x[i]);
        }
    start.push_back(n);
}

void newmarkPredictors(const double c[6], const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                       const Eigen::VectorXd& a, const Runs& pq, Eigen::VectorXd& p,
                       Eigen::VectorXd& q) {
    const int n = static_cast<int>(u.size());
    p.resize(n);
    q.resize(n);
    for (std::size_t k = 0; k + 1 < pq.start.size(); ++k) {
        const int lo = pq.start[k], len = pq.start[k + 1] - lo;
        predictorsConstant(c, u.data() + lo, v.data() + lo, a.data() + lo, pq.value[k],
                           p.data() + lo, q.data() + lo, len);
    }
}

void centralDifferenceStep(const SymmetricDiagonals& negK, const SparseEntries& negExtra,
                           const Eigen::VectorXd& f, const Eigen::VectorXd& fnl,
                           const Eigen::VectorXd& beta, const Eigen::VectorXd& alpha,
                           const Eigen::VectorXd& invM, double dt, Eigen::VectorXd& w,
                           std::vector<double>& vSaved, Eigen::VectorXd& u, Eigen::VectorXd& v,
                           Eigen::VectorXd& a) {
    const int n = static_cast<int>(u.size());
    w.resize(n);
    a.resize(n);
    shiftedSum(u.data(), beta.data(), v.data(), w.data(), n);
    // The extra entries read v before the update reaches their column.
    vSaved.resize(negExtra.value.size());
    for (std::size_t k = 0; k < vSaved.size(); ++k)
        vSaved[k] = v[negExtra.col[k]];
    constexpr int kTile = 256;
    alignas(32) double g[kTile], r[kTile];
    for (int lo = 0; lo < n; lo += kTile) {
        const int hi = std::min(n, lo + kTile);
        difference(f.data() + lo, fnl.data() + lo, g, hi - lo);
        negK.multiplyAddRows(g, w.data(), r, lo, hi);
        for (std::size_t k = 0; k < vSaved.size(); ++k) {
            const int row = negExtra.row[k];
            if (row >= lo && row < hi)
                r[row - lo] += negExtra.value[k] * vSaved[k];
        }
        leapfrogUpdate(r, invM.data() + lo, alpha.data() + lo, dt, u.data() + lo, v.data() + lo,
                       a.data() + lo, hi - lo);
    }
}

void newmarkUpdate(double c0, double c1, double c2, double dt, double gamma, Eigen::VectorXd& u1,
                   Eigen::VectorXd& u, Eigen::VectorXd& v, Eigen::VectorXd& a) {
    updateLoop(c0, c1, c2, dt, gamma, u1.data(), u.data(), v.data(), a.data(),
               static_cast<int>(u.size()));
    u.swap(u1);
}

}  // namespace catenaria::dynamics
