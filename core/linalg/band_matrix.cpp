#include "linalg/band_matrix.hpp"

#include <algorithm>

#include "linalg/banded_ldlt.hpp"

namespace catenaria::linalg {
namespace {

template <int W, bool Add>
void bandProduct(const double* b, const double* x, double* y, int n) {
    constexpr int S = 2 * W + 1;
    auto edgeRow = [&](int i) {
        double s = 0.0;
        for (int k = 0; k < S; ++k) {
            const int j = i - W + k;
            if (j >= 0 && j < n)
                s += b[static_cast<std::size_t>(i) * S + k] * x[j];
        }
        y[i] = Add ? y[i] + s : s;
    };
    for (int i = 0; i < std::min(W, n); ++i)
        edgeRow(i);
    for (int i = W; i < n - W; ++i) {
        const double* bi = b + static_cast<std::size_t>(i) * S;
        const double* xi = x + i - W;
        double s0 = 0.0, s1 = 0.0;
        for (int k = 0; k + 1 < S; k += 2) {
            s0 += bi[k] * xi[k];
            s1 += bi[k + 1] * xi[k + 1];
        }
        if constexpr (S % 2)
            s0 += bi[S - 1] * xi[S - 1];
        y[i] = Add ? y[i] + (s0 + s1) : s0 + s1;
    }
    for (int i = std::max(W, n - W); i < n; ++i)
        edgeRow(i);
}

template <bool Add>
void dispatch(int w, const double* b, const double* x, double* y, int n) {
    switch (w) {
        case 0:
            bandProduct<0, Add>(b, x, y, n);
            break;
        case 1:
            bandProduct<1, Add>(b, x, y, n);
            break;
        case 2:
            bandProduct<2, Add>(b, x, y, n);
            break;
        case 3:
            bandProduct<3, Add>(b, x, y, n);
            break;
        case 4:
            bandProduct<4, Add>(b, x, y, n);
            break;
        case 5:
            bandProduct<5, Add>(b, x, y, n);
            break;
        case 6:
            bandProduct<6, Add>(b, x, y, n);
            break;
        case 7:
            bandProduct<7, Add>(b, x, y, n);
            break;
        case 8:
            bandProduct<8, Add>(b, x, y, n);
            break;
        default: {
            const int s = 2 * w + 1;
            for (int i = 0; i < n; ++i) {
                double acc = 0.0;
                for (int k = 0; k < s; ++k) {
                    const int j = i - w + k;
                    if (j >= 0 && j < n)
                        acc += b[static_cast<std::size_t>(i) * s + k] * x[j];
                }
                y[i] = Add ? y[i] + acc : acc;
            }
        }
    }
}

}  // namespace

BandMatrix::BandMatrix(const Eigen::SparseMatrix<double>& a)
    : m_n(static_cast<int>(a.rows())), m_w(BandedLdlt::bandwidthOf(a)) {
    const int s = 2 * m_w + 1;
    m_b.assign(static_cast<std::size_t>(m_n) * s, 0.0);
    for (int c = 0; c < a.outerSize(); ++c)
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it)
            m_b[static_cast<std::size_t>(it.row()) * s + (c - it.row() + m_w)] += it.value();
}

void BandMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
    y.resize(m_n);
    dispatch<false>(m_w, m_b.data(), x.data(), y.data(), m_n);
}

void BandMatrix::multiplyAdd(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
    dispatch<true>(m_w, m_b.data(), x.data(), y.data(), m_n);
}

}  // namespace catenaria::linalg
