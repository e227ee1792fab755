// Dynamics against closed forms: natural frequencies, a moving load, energy conservation.
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/test_system_fixtures.hpp"
#include "dynamics/pantograph_block.hpp"
#include "dynamics/time_integrator.hpp"
#include "model/reference_cases.hpp"
#include "support/approx.hpp"

using namespace catenaria;
using std::numbers::pi;

namespace {

std::vector<double> frequencies(const dynamics::SecondOrderSystem& s, int count) {
    const Eigen::MatrixXd k = Eigen::MatrixXd(s.stiffness());
    const Eigen::MatrixXd m = Eigen::MatrixXd(s.mass());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(k, m);
    std::vector<double> out;
    for (int i = 0; i < count; ++i)
        out.push_back(std::sqrt(es.eigenvalues()[i]));
    return out;
}

// ω_n of a pinned tensioned beam: (nπ/L)·√(T/ρ)·√(1 + (nπ/L)²·EI/T).
double beamOmega(int n, double L, double rho, double ei, double t) {
    const double k = n * pi / L;
    return k * std::sqrt(t / rho) * std::sqrt(1.0 + k * k * ei / t);
}

class PantographSystem final : public dynamics::SecondOrderSystem {
  public:
    explicit PantographSystem(const PantographType& p) {
        const auto b = dynamics::buildPantographBlock(p, 0.0);
        m_k = b.stiffness.sparseView();
        m_m = Eigen::MatrixXd(b.mass.asDiagonal()).sparseView();
        m_c.resize(b.mass.size(), b.mass.size());
        m_f = Eigen::VectorXd::Zero(b.mass.size());
        m_l = b.mass;
    }
    int size() const override { return static_cast<int>(m_l.size()); }
    const dynamics::SparseMatrix& stiffness() const override { return m_k; }
    const dynamics::SparseMatrix& mass() const override { return m_m; }
    const dynamics::SparseMatrix& damping() const override { return m_c; }
    const Eigen::VectorXd& lumpedMass() const override { return m_l; }
    const Eigen::VectorXd& load() const override { return m_f; }
    const std::vector<dynamics::NonlinearElement>& droppers() const override { return m_none; }

  private:
    dynamics::SparseMatrix m_k, m_m, m_c;
    Eigen::VectorXd m_f, m_l;
    std::vector<dynamics::NonlinearElement> m_none;
};

const dynamics::ContactProvider kNoContacts =
    [](double, std::vector<dynamics::NonlinearElement>& c) { c.clear(); };

}  // namespace

TEST_CASE("natural frequencies of a tensioned wire converge to the closed form",
          "[core][dynamics]") {
    const double L = 60.0, rho = 1.35, ei = 195.0, t = 20000.0;
    std::vector<double> err;
    for (int n : {30, 60, 120}) {
        test::BeamSystem s(L, n, rho, ei, t, false);
        const auto w = frequencies(s, 10);
        double worst = 0.0;
        for (int i = 0; i < 10; ++i)
            worst = std::max(worst, std::abs(w[i] / beamOmega(i + 1, L, rho, ei, t) - 1.0));
        err.push_back(worst);
    }
    INFO("relative errors " << err[0] << ", " << err[1] << ", " << err[2]);
    CHECK(err[2] < 1e-7);
    CHECK(test::observedOrder(err[0], err[1]) > 3.5);
    // Lumped mass: still converges (second order), the first mode within 0.1 %.
    test::BeamSystem lumped(L, 120, rho, ei, t, true);
    const auto wl = frequencies(lumped, 1);
    CHECK(test::near(wl[0], beamOmega(1, L, rho, ei, t), 0.0, 1e-3));
}

TEST_CASE("the two-mass pantograph vibrates at its closed-form frequencies", "[core][dynamics]") {
    const PantographType p = en50318Pantograph();
    PantographSystem s(p);
    // det(K − ω²M) = 0: m1 m2 λ² − (m1 (k1 + k2) + m2 k1) λ + k1 k2 = 0.
    const double m1 = p.masses[0], m2 = p.masses[1], k1 = p.stiffness[0], k2 = p.stiffness[1];
    const double a = m1 * m2, b = -(m1 * (k1 + k2) + m2 * k1), c = k1 * k2;
    const double l1 = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
    const double l2 = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
    const auto w = frequencies(s, 2);
    CHECK(test::near(w[0], std::sqrt(l1), 0.0, 1e-12));
    CHECK(test::near(w[1], std::sqrt(l2), 0.0, 1e-12));

    // Free vibration in the first mode with Newmark: the period from zero crossings.
    const Eigen::VectorXd k = Eigen::VectorXd::Zero(0);
    Eigen::Matrix2d km = Eigen::MatrixXd(s.stiffness());
    const Eigen::Vector2d mode(k1 / (k1 - m1 * l1), 1.0);  // from the first row of (K − λM)
    REQUIRE(
        std::abs(
            (km - l1 * Eigen::Matrix2d(Eigen::Vector2d(m1, m2).asDiagonal())).row(0).dot(mode)) <
        1e-9);
    dynamics::State st;
    st.u = 0.01 * mode;
    st.v = Eigen::VectorXd::Zero(2);
    st.a = -(Eigen::Vector2d(1 / m1, 1 / m2).asDiagonal() * (km * st.u));
    const double period = 2 * pi / std::sqrt(l1), dt = period / 2000;
    auto integ = dynamics::makeNewmark(0.0);
    integ->init(s, dt, st, kNoContacts);
    std::vector<double> forces, crossings;
    double prev = st.u[1];
    for (int i = 0; i < 6000; ++i) {
        integ->step(st, kNoContacts, forces);
        if (prev > 0.0 && st.u[1] <= 0.0)
            crossings.push_back(st.t - dt * st.u[1] / (st.u[1] - prev));
        prev = st.u[1];
    }
    REQUIRE(crossings.size() >= 2);
    const double measured = crossings.back() - crossings[crossings.size() - 2];
    INFO("period " << measured << " s, closed form " << period << " s");
    // Average acceleration lengthens the period by (ωdt)²/12.
    CHECK(test::near(measured, period, 0.0, 1e-5));
}

TEST_CASE("a constant force moving along a tensioned wire follows the modal closed form",
          "[core][dynamics]") {
    // String (EI = 0) 60 m, 20 kN, 1.35 kg/m; wave speed c = 121.7 m/s; force 100 N at 0.5 c,
    // applied through a Lagrange contact to a head of negligible mass pushed up by 100 N.
    const double L = 60.0, rho = 1.35, t = 20000.0, f = 100.0;
    const double c = std::sqrt(t / rho), v = 0.5 * c;
    test::BeamSystem s(L, 240, rho, 0.0, t, false, {1e-6});
    s.load()[s.extraDof(0)] = f;
    const int head = s.extraDof(0);
    dynamics::ContactProvider contact = [&](double time,
                                            std::vector<dynamics::NonlinearElement>& out) {
        out.resize(1);
        out[0].b.index = {head};
        out[0].b.value = {1.0};
        s.addWire(std::min(v * time, L), -1.0, out[0].b);
        out[0].law = {dynamics::LawKind::Lagrange, 0.0, 0.0};
    };
    auto exact = [&](double x, double time) {
        double w = 0.0;
        for (int n = 1; n <= 4000; ++n) {
            const double on = n * pi * c / L, Om = n * pi * v / L;
            w += 2 * f / (rho * L) * std::sin(n * pi * x / L) / (on * on - Om * Om) *
                 (std::sin(Om * time) - Om / on * std::sin(on * time));
        }
        return w;
    };
    dynamics::State st;
    st.u = Eigen::VectorXd::Zero(s.size());
    st.v = st.u;
    st.a = st.u;
    const double dt = 2.5e-4, duration = L / v;
    auto integ = dynamics::makeNewmark(0.0);
    integ->init(s, dt, st, contact);
    std::vector<double> forces;
    double worst = 0.0, peak = 0.0;
    const int steps = static_cast<int>(duration / dt);
    for (int i = 1; i < steps; ++i) {
        integ->step(st, contact, forces);
        if (i % 100 == 0) {
            const double w = s.wireAt(L / 2, st.u), we = exact(L / 2, st.t);
            worst = std::max(worst, std::abs(w - we));
            peak = std::max(peak, std::abs(we));
            INFO("force " << forces[0]);
            // The head has next to no inertia; the multiplier carries the small undamped
            // acceleration noise of a position constraint under average acceleration.
            CHECK(test::near(forces[0], f, 0.0, 1e-2));
        }
    }
    INFO("largest error at mid-span " << worst << " m of a peak " << peak << " m");
    CHECK(worst < 0.01 * peak);
}

TEST_CASE("undamped Newmark conserves the energy of a tensioned beam", "[core][dynamics]") {
    test::BeamSystem s(60.0, 120, 1.35, 195.0, 20000.0, false);
    dynamics::State st;
    st.u = Eigen::VectorXd::Zero(s.size());
    for (int i = 0; i < s.size(); i += 2)
        st.u[i] = 0.05 * std::sin(pi * i / s.size() * 3.0);
    st.v = Eigen::VectorXd::Zero(s.size());
    {
        Eigen::SimplicialLDLT<dynamics::SparseMatrix> mf(s.mass());
        st.a = -mf.solve(s.stiffness() * st.u);
    }
    auto energy = [&](const dynamics::State& x) {
        return 0.5 * x.v.dot(s.mass() * x.v) + 0.5 * x.u.dot(s.stiffness() * x.u);
    };
    const double e0 = energy(st);
    auto integ = dynamics::makeNewmark(0.0);
    integ->init(s, 1e-3, st, kNoContacts);
    std::vector<double> forces;
    double drift = 0.0;
    for (int i = 0; i < 3000; ++i) {
        integ->step(st, kNoContacts, forces);
        drift = std::max(drift, std::abs(energy(st) / e0 - 1.0));
    }
    INFO("largest relative energy drift " << drift);
    CHECK(drift < 1e-9);
}
