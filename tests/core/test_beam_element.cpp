// Tensioned Hermite beam against closed-form solutions.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>

#include "fem/beam_element.hpp"
#include "support/approx.hpp"

using namespace catenaria;

namespace {

// Pinned–pinned beam of length L on n equal elements, EI, T; load: uniform q and/or point P at
// node `loadNode`. Returns nodal w (n+1 values).
Eigen::VectorXd solveBeam(double L, int n, double ei, double t, double q, double p, int loadNode) {
    const int ndof = 2 * (n + 1);
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(ndof, ndof);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(ndof);
    const double h = L / n;
    for (int e = 0; e < n; ++e) {
        const fem::Matrix4 ke = fem::bendingStiffness(ei, h) + fem::geometricStiffness(t, h);
        k.block<4, 4>(2 * e, 2 * e) += ke;
        f.segment<4>(2 * e) += fem::uniformLoad(q, h);
    }
    f[2 * loadNode] += p;
    // w = 0 at both ends: drop those rows and columns.
    std::vector<int> keep;
    for (int i = 0; i < ndof; ++i)
        if (i != 0 && i != 2 * n)
            keep.push_back(i);
    Eigen::MatrixXd kr(keep.size(), keep.size());
    Eigen::VectorXd fr(keep.size());
    for (std::size_t i = 0; i < keep.size(); ++i) {
        fr[i] = f[keep[i]];
        for (std::size_t j = 0; j < keep.size(); ++j)
            kr(i, j) = k(keep[i], keep[j]);
    }
    const Eigen::VectorXd ur = kr.ldlt().solve(fr);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(ndof);
    for (std::size_t i = 0; i < keep.size(); ++i)
        u[keep[i]] = ur[i];
    Eigen::VectorXd w(n + 1);
    for (int i = 0; i <= n; ++i)
        w[i] = u[2 * i];
    return w;
}

// Closed form: EI w'''' − T w'' = P δ(x − a), w = w'' = 0 at 0 and L; k² = T/EI.
double pointLoadExact(double x, double a, double L, double ei, double t, double p) {
    if (x > a)
        return pointLoadExact(L - x, L - a, L, ei, t, p);
    const double k = std::sqrt(t / ei);
    return p / t *
           ((L - a) * x / L - std::sinh(k * (L - a)) * std::sinh(k * x) / (k * std::sinh(k * L)));
}

}  // namespace

TEST_CASE("a tensioned wire without bending stiffness sags as rho g x (L - x) / 2T",
          "[core][fem]") {
    const double L = 60.0, t = 20000.0, rho = 1.35, g = 9.81;
    for (int n : {3, 7, 40}) {
        const Eigen::VectorXd w = solveBeam(L, n, 0.0, t, -rho * g, 0.0, 0);
        double worst = 0.0;
        for (int i = 0; i <= n; ++i) {
            const double x = L * i / n;
            const double exact = -rho * g * x * (L - x) / (2.0 * t);
            worst = std::max(worst, std::abs(w[i] - exact));
        }
        INFO("n = " << n << ", worst nodal error " << worst);
        CHECK(worst < 1e-13);
    }
}

TEST_CASE("a tensioned beam under a point load converges to the hyperbolic closed form",
          "[core][fem]") {
    // Contact-wire data: EI 195 N m², T 20 kN, 10 m long, load at L/3.
    const double L = 10.0, ei = 195.0, t = 20000.0, p = 100.0;
    std::vector<double> errors;
    // The tension's boundary layer 1/k = 0.1 m must be resolved: h from 0.21 m to 0.026 m.
    std::vector<int> ns = {48, 96, 192, 384};
    for (int n : ns) {
        const Eigen::VectorXd w = solveBeam(L, n, ei, t, 0.0, p, n / 3);
        double worst = 0.0;
        for (int i = 0; i <= n; ++i) {
            const double x = L * i / n;
            worst = std::max(worst, std::abs(w[i] - pointLoadExact(x, L / 3.0, L, ei, t, p)));
        }
        errors.push_back(worst);
    }
    const double scale = pointLoadExact(L / 3.0, L / 3.0, L, ei, t, p);
    for (std::size_t i = 1; i < errors.size(); ++i) {
        const double order = test::observedOrder(errors[i - 1], errors[i]);
        INFO("n = " << ns[i] << ": error " << errors[i] << " (relative " << errors[i] / scale
                    << "), observed order " << order);
        CHECK(order > 3.5);
    }
    CHECK(errors.back() / scale < 1e-5);
}

TEST_CASE("consistent and lumped beam mass hold the element's mass", "[core][fem]") {
    const double rho = 1.35, h = 0.4;
    const fem::Matrix4 m = fem::consistentMass(rho, h);
    // Rigid translation: 1ᵀ M 1 over the translational DOFs equals ρh.
    Eigen::Vector4d tr(1, 0, 1, 0);
    CHECK(test::near(tr.dot(m * tr), rho * h, 1e-14));
    const fem::Vector4 l = fem::lumpedMass(rho, h);
    CHECK(test::near(l[0] + l[2], rho * h, 1e-14));
    CHECK(l[1] > 0.0);
}
