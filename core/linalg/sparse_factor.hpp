// Sparse symmetric positive-definite factorization behind one interface: Eigen's simplicial
// LDLᵀ (natural or AMD ordering), CHOLMOD (SuiteSparse), a dense-band LDLᵀ (banded_ldlt.hpp) or
// the same split into independent blocks solved side by side (partitioned_band_ldlt.hpp).
// Catenary matrices are numbered node by node, so the natural ordering is banded and keeps the
// factor small. Not thread-safe: one factor per thread.
#pragma once

#include <Eigen/SparseCore>
#include <memory>
#include <string>

namespace catenaria::linalg {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Vector = Eigen::VectorXd;

enum class FactorBackend { EigenNatural, EigenAmd, Cholmod, Banded, PartitionedBanded };

const char* backendName(FactorBackend b);

class SparseFactor {
  public:
    explicit SparseFactor(FactorBackend backend = FactorBackend::EigenNatural);
    ~SparseFactor();
    SparseFactor(SparseFactor&&) noexcept;
    SparseFactor& operator=(SparseFactor&&) noexcept;

    // Factorizes the symmetric matrix a (both triangles or the lower one stored).
    // Returns false when a is not positive definite (or the factorization failed).
    bool factorize(const SparseMatrix& a);
    // Solves A x = b in place.
    void solveInPlace(Vector& b) const;
    // b ← A⁻¹ b + d∘q (d, q of b's size; Newmark's u_lin = K_eff⁻¹ r + (β/b)∘q). The split
    // banded backend adds the product while it writes the blocks back (no pass of its own).
    void solveInPlace(Vector& b, const Vector& d, const Vector& q) const;
    Vector solve(const Vector& b) const;
    // Non-zeros of the factor L (including the diagonal).
    long nnzL() const;
    FactorBackend backend() const { return m_backend; }

  private:
    struct Impl;
    FactorBackend m_backend;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace catenaria::linalg
