#include "linalg/partitioned_band_ldlt.hpp"

#include <algorithm>
#include <cmath>

#include "linalg/banded_ldlt.hpp"
#include "linalg/lane_kernels.hpp"

namespace catenaria::linalg {
namespace {

// Rows per block for n unknowns in P blocks and P − 1 separators of w rows.
int blockLength(int n, int lanes, int w) {
    return (n - (lanes - 1) * w + lanes - 1) / lanes;
}

}  // namespace

// Eight lanes once each block is long against its spikes (measured at 4 802 and 9 602 unknowns,
// w = 5: with AVX-512 8 lanes are 10–20 % faster than 4, with AVX2 within ±5 %; from ~48 000
// unknowns the factor no longer fits the second-level cache and both are bound by its loads,
// equal within 3 %). The SSE2 baseline has too few registers for 8: 4 lanes (15.5 µs at 4 802
// unknowns against 20.5).
int PartitionedBandLdlt::lanesFor(int n, int w, SimdLevel s) {
    if (s == SimdLevel::Baseline)
        return 4;
    return blockLength(n, 8, w) >= 64 * w ? 8 : 4;
}

void PartitionedBandLdlt::forceSimdLevel(SimdLevel s) {
    m_simd = std::min(s, cpuSimdLevel());
}

bool PartitionedBandLdlt::factorize(const Eigen::SparseMatrix<double>& a, int lanes) {
    using Sparse = Eigen::SparseMatrix<double>;
    m_n = static_cast<int>(a.rows());
    m_w = std::max(1, BandedLdlt::bandwidthOf(a));
    const int w = m_w;
    const int P = lanes == 0 ? lanesFor(m_n, w, m_simd) : lanes;
    if (std::find(std::begin(kLaneCounts), std::end(kLaneCounts), P) == std::end(kLaneCounts))
        return false;
    m_lanes = P;
    m_len = blockLength(m_n, P, w);
    if (m_len < 16 * w)
        return false;
    m_start.assign(P, 0);
    m_count.assign(P, 0);
    for (int p = 0; p < P; ++p) {
        m_start[p] = p * (m_len + w);
        m_count[p] = p + 1 < P ? m_len : m_n - m_start[p];
    }
    if (m_count[P - 1] < 1)
        return false;
    // Global row → (block, local row) or separator unknown.
    std::vector<int> blockOf(m_n, -1), localOf(m_n, -1), sepOf(m_n, -1);
    m_sepRow.clear();
    for (int p = 0; p < P; ++p)
        for (int r = 0; r < m_count[p]; ++r) {
            blockOf[m_start[p] + r] = p;
            localOf[m_start[p] + r] = r;
        }
    for (int i = 0; i < m_n; ++i)
        if (blockOf[i] < 0) {
            sepOf[i] = static_cast<int>(m_sepRow.size());
            m_sepRow.push_back(i);
        }
    const int ns = static_cast<int>(m_sepRow.size());

    // The blocks (the last one padded with identity rows to m_len) and the couplings.
    std::vector<std::vector<Eigen::Triplet<double>>> bt(P);
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(ns, ns);
    m_coupling.clear();
    // The lower triangle only (the matrix may hold both or just that one).
    for (int c = 0; c < a.outerSize(); ++c)
        for (Sparse::InnerIterator it(a, c); it; ++it) {
            const int i = static_cast<int>(it.row());
            if (i < c || it.value() == 0.0)
                continue;
            if (blockOf[i] >= 0 && blockOf[c] >= 0) {
                if (blockOf[i] != blockOf[c])
                    return false;  // wider than w: cannot happen for a banded matrix
                bt[blockOf[i]].emplace_back(localOf[i], localOf[c], it.value());
            } else if (sepOf[i] >= 0 && sepOf[c] >= 0) {
                s(sepOf[i], sepOf[c]) += it.value();
                if (i != c)
                    s(sepOf[c], sepOf[i]) += it.value();
            } else if (sepOf[i] >= 0) {
                m_coupling.push_back({sepOf[i], blockOf[c], localOf[c], it.value()});
            } else {
                m_coupling.push_back({sepOf[c], blockOf[i], localOf[i], it.value()});
            }
        }
    for (int r = m_count[P - 1]; r < m_len; ++r)
        bt[P - 1].emplace_back(r, r, 1.0);

    // w zero rows after the last: the backward pass reads L(r + j, r) for j ≤ w.
    m_l.assign(static_cast<std::size_t>(m_len + w) * w * P, 0.0);
    m_invD.assign(static_cast<std::size_t>(m_len) * P, 1.0);
    // Spikes: z = A_pp⁻¹ A(block p, separator column) for every separator unknown coupled to
    // this block (those of the separator above it reach its first w rows, those below its last
    // w), and their share of the Schur complement; kept where |z| > 1e-18 max|z|.
    struct Spike {
        int sep, block;
        bool above;
        int lo, hi;
        Eigen::VectorXd z;
    };
    std::vector<Spike> spikes;
    m_top = 0;
    m_bottom = 0;
    for (int p = 0; p < P; ++p) {
        Sparse block(m_len, m_len);
        block.setFromTriplets(bt[p].begin(), bt[p].end());
        BandedLdlt f;
        if (!f.factorize(block, w) || f.bandwidth() != w)
            return false;
        for (int r = 0; r < m_len; ++r) {
            for (int k = 0; k < w; ++k)
                m_l[(static_cast<std::size_t>(r) * w + k) * P + p] =
                    f.lower()[static_cast<std::size_t>(r) * w + k];
            m_invD[static_cast<std::size_t>(r) * P + p] = f.inverseDiagonal()[r];
        }
        std::vector<int> seps;
        for (const auto& cp : m_coupling)
            if (cp.block == p && std::find(seps.begin(), seps.end(), cp.sep) == seps.end())
                seps.push_back(cp.sep);
        for (int sc : seps) {
            Eigen::VectorXd z = Eigen::VectorXd::Zero(m_len);
            for (const auto& cp : m_coupling)
                if (cp.block == p && cp.sep == sc)
                    z[cp.row] += cp.value;
            f.solveInPlace(z);
            for (const auto& cp : m_coupling)
                if (cp.block == p)
                    s(cp.sep, sc) -= cp.value * z[cp.row];
            const double cut = 1e-18 * z.cwiseAbs().maxCoeff();
            int lo = 0, hi = m_count[p] - 1;
            while (lo < hi && std::abs(z[lo]) <= cut)
                ++lo;
            while (hi > lo && std::abs(z[hi]) <= cut)
                --hi;
            const bool above = sc / w == p - 1;
            if (above)
                m_top = std::max(m_top, hi + 1);
            else
                m_bottom = std::max(m_bottom, m_len - lo);
            spikes.push_back({sc, p, above, lo, hi, std::move(z)});
        }
    }
    m_zTop.assign(static_cast<std::size_t>(m_top) * w * P, 0.0);
    m_zBottom.assign(static_cast<std::size_t>(m_bottom) * w * P, 0.0);
    for (const auto& sp : spikes) {
        const int c = sp.sep % w;
        for (int r = sp.lo; r <= sp.hi; ++r) {
            if (sp.above)
                m_zTop[(static_cast<std::size_t>(r) * w + c) * P + sp.block] = sp.z[r];
            else
                m_zBottom[(static_cast<std::size_t>(r - (m_len - m_bottom)) * w + c) * P +
                          sp.block] = sp.z[r];
        }
    }
    // S⁻¹ itself: a product by it is (P−1)²w² independent multiply-adds, where the two
    // triangular solves of its Cholesky factor would be chains of (P−1)·w rows each.
    const Eigen::LLT<Eigen::MatrixXd> schur(s);
    if (schur.info() != Eigen::Success)
        return false;
    m_schurInverse = schur.solve(Eigen::MatrixXd::Identity(ns, ns));
    m_y.assign(static_cast<std::size_t>(m_len) * P, 0.0);
    m_rs.resize(ns);
    m_xs.resize(ns);
    return true;
}

void PartitionedBandLdlt::solveInPlace(Eigen::VectorXd& b) const {
    solve(b, nullptr, nullptr);
}

void PartitionedBandLdlt::solveInPlace(Eigen::VectorXd& b, const Eigen::VectorXd& d,
                                       const Eigen::VectorXd& q) const {
    solve(b, &d, &q);
}

void PartitionedBandLdlt::solve(Eigen::VectorXd& b, const Eigen::VectorXd* d,
                                const Eigen::VectorXd* q) const {
    const int P = m_lanes;
    double* block[kMaxLanes];
    const double* dBlock[kMaxLanes];
    const double* qBlock[kMaxLanes];
    for (int p = 0; p < P; ++p) {
        block[p] = b.data() + m_start[p];
        if (d) {
            dBlock[p] = d->data() + m_start[p];
            qBlock[p] = q->data() + m_start[p];
        }
    }
    const int ns = static_cast<int>(m_sepRow.size());
    LaneSolveArgs args;
    args.lanes = P;
    args.w = m_w;
    args.len = m_len;
    args.l = m_l.data();
    args.invD = m_invD.data();
    args.y = m_y.data();
    args.block = block;
    args.count = m_count.data();
    args.d = d ? dBlock : nullptr;
    args.q = d ? qBlock : nullptr;
    args.ns = ns;
    args.schurInverse = m_schurInverse.data();
    args.rs = m_rs.data();
    args.xs = m_xs.data();
    args.top = m_top;
    args.bottom = m_bottom;
    args.zTop = m_zTop.data();
    args.zBottom = m_zBottom.data();
    blockSolves(args, m_simd);
    // r_S = b_S − A_SB y (the separator rows of b are not block rows: still the right-hand side).
    const double* y = m_y.data();
    for (int i = 0; i < ns; ++i)
        m_rs[i] = b[m_sepRow[i]];
    for (const auto& c : m_coupling)
        m_rs[c.sep] -= c.value * y[static_cast<std::size_t>(c.row) * P + c.block];
    finishSolve(args, m_simd);
    for (int i = 0; i < ns; ++i) {
        const int row = m_sepRow[i];
        b[row] = d ? m_xs[i] + (*d)[row] * (*q)[row] : m_xs[i];
    }
}

long PartitionedBandLdlt::storedEntries() const {
    long n = static_cast<long>(m_l.size() + m_invD.size());
    n += static_cast<long>(m_zTop.size() + m_zBottom.size());
    return n + static_cast<long>(m_schurInverse.size());
}

}  // namespace catenaria::linalg
