// A sparse matrix stored as a dense band of half-width w (row i holds columns i−w … i+w),
// for fast products y = A·x with the bandwidth known at compile time (w ≤ 8; wider matrices
// fall back to a generic loop). Built from any Eigen sparse matrix whose entries lie in the band.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

namespace catenaria::linalg {

class BandMatrix {
  public:
    BandMatrix() = default;
    explicit BandMatrix(const Eigen::SparseMatrix<double>& a);
    // y = A x (y must not alias x).
    void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
    // y += A x.
    void multiplyAdd(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
    int bandwidth() const { return m_w; }
    int rows() const { return m_n; }

  private:
    int m_n = 0, m_w = 0;
    std::vector<double> m_b;  // row i: A(i, i−w … i+w), zero outside the matrix
};

}  // namespace catenaria::linalg
