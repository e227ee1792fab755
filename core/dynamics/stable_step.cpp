// Stable step of central differences: ω_max² = λ_max(M^{-½} K M^{-½}) by Lanczos with full
// reorthogonalization (80 steps; the Ritz value plus its residual bound, so the estimate is
// not below the true value by more than round-off), the penalty contact stiffness included.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "dynamics/system.hpp"
#include "dynamics/time_integrator.hpp"

namespace catenaria::dynamics {

Vector System::contactStiffnessBound() const {
    // Penalty contact: k at the head and at the wire (worst place: a node).
    double kc = 0.0;
    for (std::size_t p = 0; p < m_case->train.size(); ++p)
        for (std::size_t j = 0; j < m_case->train[p].type.contactElements.size(); ++j) {
            const ScalarLaw l = contactLaw(static_cast<int>(p), static_cast<int>(j));
            if (l.kind == LawKind::Penalty)
                kc = std::max(kc, l.stiffness);
        }
    Vector kDiag = Vector::Zero(m_size);
    for (const auto& pd : m_pantos)
        kDiag[pd.first] += kc;
    for (int cat = 0; cat < static_cast<int>(m_statics->catenaries.size()); ++cat) {
        const auto& mesh = *m_statics->catenaries[cat].mesh;
        for (int node = 0; node < mesh.nodeCount(); ++node) {
            const int d = mesh.dof(node, fem::Wire::Contact, false);
            if (d >= 0)
                kDiag[m_catOffset[cat] + d] += kc;
        }
    }
    return kDiag;
}

double System::rayleighAlpha() const {
    double a = 0.0;
    for (const auto& cat : m_case->catenaries)
        a = std::max(a, cat.rayleighAlpha);
    return a;
}

double System::rayleighBeta() const {
    double b = 0.0;
    for (const auto& cat : m_case->catenaries)
        b = std::max(b, cat.rayleighBeta);
    return b;
}

double stableTimeStep(const SecondOrderSystem& sys) {
    const int n = sys.size();
    const Vector dInvSqrt = sys.lumpedMass().cwiseSqrt().cwiseInverse();
    Vector kDiag = sys.contactStiffnessBound();
    if (kDiag.size() != n)
        kDiag = Vector::Zero(n);
    auto apply = [&](const Vector& v) {
        const Vector s = v.cwiseProduct(dInvSqrt);
        Vector r = sys.stiffness() * s + kDiag.cwiseProduct(s);
        return Vector(r.cwiseProduct(dInvSqrt));
    };
    const int m = std::min(n, 80);
    std::vector<Vector> q;
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Vector v(n);
    for (int i = 0; i < n; ++i)
        v[i] = uni(rng);
    v.normalize();
    std::vector<double> alpha, beta;
    for (int j = 0; j < m; ++j) {
        q.push_back(v);
        Vector w = apply(v);
        const double a = w.dot(v);
        for (const auto& qi : q)
            w -= w.dot(qi) * qi;  // full reorthogonalization
        for (const auto& qi : q)
            w -= w.dot(qi) * qi;
        alpha.push_back(a);
        const double b = w.norm();
        beta.push_back(b);
        if (b < 1e-12 * std::abs(a))
            break;
        v = w / b;
    }
    const int k = static_cast<int>(alpha.size());
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(k, k);
    for (int i = 0; i < k; ++i) {
        t(i, i) = alpha[i];
        if (i + 1 < k)
            t(i, i + 1) = t(i + 1, i) = beta[i];
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(t);
    const double theta = es.eigenvalues()[k - 1];
    const double resid = std::abs(beta[k - 1] * es.eigenvectors()(k - 1, k - 1));
    const double omega = std::sqrt(theta + resid);
    const double betaR = sys.rayleighBeta(), alphaR = sys.rayleighAlpha();
    const double xi = 0.5 * (betaR * omega + alphaR / omega);
    return 2.0 / omega * (std::sqrt(1.0 + xi * xi) - xi);
}

}  // namespace catenaria::dynamics
