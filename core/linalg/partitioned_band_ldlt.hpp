// Banded SPD solve split into independent chains (SPIKE-like, issue 16 item 2).
//
// A banded substitution is one long dependency chain: row i waits for row i−1, so a solve costs
// the latency of one multiply-add per row however wide the machine is. Here the unknowns are
// cut into P blocks ("lanes": 4 or 8) of equal length separated by P−1 separators of w rows
// (w the half-bandwidth), which decouple the blocks completely:
//   A = [A_B  A_BS; A_SB  A_SS],  A_B = diag(A_00 … A_PP) each banded,
//   S = A_SS − A_SB A_B⁻¹ A_BS   (dense, (P−1)·w square; its inverse is kept),
//   y = A_B⁻¹ b_B,  x_S = S⁻¹ (b_S − A_SB y),  x_B = y − Z x_S,  Z = A_B⁻¹ A_BS.
// The block solves run side by side, lane p on block p (lane_kernels.hpp), so the chain is n/P
// rows long and each step is one vector operation. The columns of Z ("spikes") decay away from
// the separators; each is kept as the window where it exceeds 1e-18 of its largest entry (far
// below round-off), so the correction x_B −= Z x_S touches only the rows near the separators.
//
// Not thread-safe: solveInPlace() uses scratch buffers (one factor per thread).
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstddef>
#include <new>
#include <vector>

#include "linalg/simd.hpp"

namespace catenaria::linalg {

// std::allocator with 64-byte (cache-line) alignment: one row of eight lanes is one line.
template <class T>
struct CacheLineAllocator {
    using value_type = T;
    CacheLineAllocator() = default;
    template <class U>
    CacheLineAllocator(const CacheLineAllocator<U>&) {}
    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)));
    }
    void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
    bool operator==(const CacheLineAllocator&) const { return true; }
};

class PartitionedBandLdlt {
  public:
    // Factorizes a (both triangles or the lower one stored) split into `lanes` blocks (4 or 8;
    // 0: chosen from the size, see lanesFor()). Returns false when the matrix is not
    // positive definite or too small to split (fewer than 16·w rows per block); the caller then
    // uses an unsplit factor.
    bool factorize(const Eigen::SparseMatrix<double>& a, int lanes = 0);
    // b ← A⁻¹ b.
    void solveInPlace(Eigen::VectorXd& b) const;
    // b ← A⁻¹ b + d∘q (d, q of b's size), the product added as the blocks are written back:
    // Newmark's u_lin = K_eff⁻¹ r + (β/b)∘q without a pass of its own.
    void solveInPlace(Eigen::VectorXd& b, const Eigen::VectorXd& d, const Eigen::VectorXd& q) const;
    int bandwidth() const { return m_w; }
    int lanes() const { return m_lanes; }
    long storedEntries() const;
    // The lane count factorize(a, 0) takes for n unknowns, half-bandwidth w and kernels of
    // level s (those of simdLevel() when factorize() runs).
    static int lanesFor(int n, int w, SimdLevel s);
    // The instruction set of the lane kernels: the best the CPU has, unless a test forces a
    // lower one (a level above cpuSimdLevel() is clamped to it).
    SimdLevel simdLevel() const { return m_simd; }
    void forceSimdLevel(SimdLevel s);

  private:
    using AlignedVector = std::vector<double, CacheLineAllocator<double>>;
    struct Coupling {  // A(separator row s, block p row r) = value (= A(block, separator))
        int sep, block, row;
        double value;
    };
    void solve(Eigen::VectorXd& b, const Eigen::VectorXd* d, const Eigen::VectorXd* q) const;

    int m_n = 0, m_w = 0, m_len = 0, m_lanes = 0;
    SimdLevel m_simd = cpuSimdLevel();
    std::vector<int> m_start, m_count;  // per block: first global row, rows (≤ m_len)
    std::vector<int> m_sepRow;          // global row of separator unknown s
    AlignedVector m_l;     // ((r·w + k)·P + p): L_p(r, r − w + k); w zero rows after
    AlignedVector m_invD;  // (r·P + p)
    std::vector<Coupling> m_coupling;
    // The spikes in lane layout (lane_kernels.hpp): column c of the separator above block p in
    // its first m_top rows, of the one below in its last m_bottom rows.
    int m_top = 0, m_bottom = 0;
    AlignedVector m_zTop, m_zBottom;
    Eigen::MatrixXd m_schurInverse;
    mutable AlignedVector m_y;  // scratch, m_len·P
    mutable Eigen::VectorXd m_rs, m_xs;
};

}  // namespace catenaria::linalg
