// The memory-bound loops of a time step, each one pass over its vectors in SIMD registers
// (issue 16 item 3); compiled for the baseline and for AVX2, chosen at load time (linalg/simd.hpp).
// All vectors are over the same n DOFs; none may alias another unless stated.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

namespace catenaria::dynamics {

// A symmetric band matrix kept as its diagonals d ≥ 0 that hold a non-zero (a catenary's
// consistent mass couples a DOF only to the same wire's DOFs, so about half of the band's
// diagonals are empty), each padded with zeros to the full length.
//
// The product streams the diagonals from memory, which costs more than the arithmetic once
// they no longer fit the second-level cache (0.25 m elements: 5 diagonals of 9 602 rows,
// 384 KB). But a catenary numbered node by node has four DOFs per node, and elements of equal
// length and wire give equal rows: about 96 % of the rows equal (bit for bit) the row four
// above them. Where a whole block of 32 rows does, its diagonals are loaded once, as the block's
// first four rows, and held in registers for the other seven groups of four rows (the same
// values, the same operations in the same order: the same result bit for bit).
class SymmetricDiagonals {
  public:
    SymmetricDiagonals() = default;
    // a must be symmetric; both triangles or the lower one stored.
    explicit SymmetricDiagonals(const Eigen::SparseMatrix<double>& a);
    // y = f + A x.
    void multiplyAdd(const Eigen::VectorXd& f, const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
    // The same for rows [lo, hi) only: y[i − lo] = f[i − lo] + (A x)[i], x over all n rows.
    void multiplyAddRows(const double* f, const double* x, double* y, int lo, int hi) const;
    int size() const { return m_n; }
    int diagonals() const { return static_cast<int>(m_offset.size()); }
    // Rows equal (bit for bit) to the row four above them, and entries kept off the diagonals.
    int repeatingRows() const { return m_n - m_changed[m_n]; }
    int separateEntries() const { return static_cast<int>(m_entries.size()); }
    int bandwidth() const { return m_w; }

  private:
    int m_n = 0, m_w = 0;
    std::vector<int> m_offset;  // d₀ = 0 first
    // Diagonal k at [k·(n + 2w) + w + i] = A(i, i + d_k), zero for i < 0 or i + d_k ≥ n.
    std::vector<double> m_diag;
    // m_changed[i]: rows r < i whose stencil (every diagonal at r and at r − d) differs from
    // row r − 4's; rows [a, b) repeat the four above them iff m_changed[b] == m_changed[a].
    std::vector<int> m_changed;
    // The entries of diagonals with only a few non-zeros, both triangles, by row.
    struct Entry {
        int row, col;
        double value;
    };
    std::vector<Entry> m_entries;
};

// A few entries (i, j, value) of a sparse matrix: y += A x touching only those.
struct SparseEntries {
    std::vector<int> row, col;
    std::vector<double> value;
    explicit SparseEntries(const Eigen::SparseMatrix<double>& a = {});
    void multiplyAdd(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
};

// A per-DOF vector held as runs of equal values (a Rayleigh coefficient: one run per block of
// the system, two in a catenary with its pantographs), so that a pass reads a constant instead
// of a stream.
struct Runs {
    std::vector<int> start;  // run k is rows [start[k], start[k + 1]); start.back() = n
    std::vector<double> value;
    Runs() = default;
    explicit Runs(const Eigen::VectorXd& x);
};

// The Newmark predictors of the one-product right-hand side (newmark.cpp):
//   q = c3 u + c4 v + c5 a,  p = c0 u + c1 v + c2 a + pq∘q.
void newmarkPredictors(const double c[6], const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                       const Eigen::VectorXd& a, const Eigen::VectorXd& pq, Eigen::VectorXd& p,
                       Eigen::VectorXd& q);
// The same with pq as runs: the same operations on the same values (bit for bit).
void newmarkPredictors(const double c[6], const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                       const Eigen::VectorXd& a, const Runs& pq, Eigen::VectorXd& p,
                       Eigen::VectorXd& q);

// The Newmark update to the solution u1 of the step (u1 is left unspecified on return):
//   a₁ = c0 (u1 − u) − c1 v − c2 a,  v += dt ((1 − γ) a + γ a₁),  a = a₁,  u = u1.
void newmarkUpdate(double c0, double c1, double c2, double dt, double gamma, Eigen::VectorXd& u1,
                   Eigen::VectorXd& u, Eigen::VectorXd& v, Eigen::VectorXd& a);

// One step of central differences on a lumped mass with Rayleigh blocks (central_difference.cpp):
//   w = u + β∘v,  r = f − F_nl + (−K) w + (−C_extra) v,  a = M⁻¹ r − α∘v,  v += dt a,  u += dt v,
// −K and −C_extra given as negK and negExtra, invM the inverse lumped mass. Two passes: w, then the
// product, the extra entries and the update tile by tile (r stays in the first-level cache).
// w and vSaved are scratch (resized, so no allocation after the first call).
void centralDifferenceStep(const SymmetricDiagonals& negK, const SparseEntries& negExtra,
                           const Eigen::VectorXd& f, const Eigen::VectorXd& fnl,
                           const Eigen::VectorXd& beta, const Eigen::VectorXd& alpha,
                           const Eigen::VectorXd& invM, double dt, Eigen::VectorXd& w,
                           std::vector<double>& vSaved, Eigen::VectorXd& u, Eigen::VectorXd& v,
                           Eigen::VectorXd& a);

}  // namespace catenaria::dynamics
