// The four-bar pantograph frame (paper section 3).
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <numbers>

#include "dynamics/simulation.hpp"
#include "linkage/four_bar.hpp"
#include "model/reference_cases.hpp"
#include "model/validation.hpp"
#include "support/approx.hpp"

using namespace catenaria;
using namespace catenaria::linkage;
constexpr double kDeg = std::numbers::pi / 180.0;

TEST_CASE("a parallelogram linkage has its angles in closed form", "[core][linkage]") {
    Linkage l = exampleLinkage();
    l.a = 1.5, l.c = 1.5, l.b = 0.4, l.d = 0.4, l.phi = -50 * kDeg;
    // One branch is the parallelogram: AB ∥ OC (β = φ) and BC ∥ OA (γ = α).
    for (int branch : {1, -1}) {
        l.branch = branch;
        const auto s = solveFrame(l, 40 * kDeg);
        REQUIRE(s);
        if (std::abs(std::remainder(s->beta - l.phi, 2 * std::numbers::pi)) > 1e-9)
            continue;
        for (double a = 20; a <= 70; a += 5) {
            const auto t = solveFrame(l, a * kDeg);
            REQUIRE(t);
            CHECK(std::abs(std::remainder(t->beta - l.phi, 2 * std::numbers::pi)) < 1e-12);
            CHECK(std::abs(std::remainder(t->gamma - a * kDeg, 2 * std::numbers::pi)) < 1e-12);
            CHECK(std::abs(t->dBeta) < 1e-12);
            CHECK(test::near(t->dGamma, 1.0, 1e-12));
        }
        SUCCEED("parallelogram branch " << branch);
        return;
    }
    FAIL("no branch gave the parallelogram");
}

TEST_CASE("every derivative of the frame agrees with finite differences", "[core][linkage]") {
    const Linkage l = exampleLinkage();
    const double h = 1e-6;
    for (double deg : {25.0, 36.0, 50.0}) {
        const double a = deg * kDeg;
        const auto s = *solveFrame(l, a), sp = *solveFrame(l, a + h), sm = *solveFrame(l, a - h);
        INFO("alpha = " << deg << " deg");
        CHECK(test::near(s.dBeta, (sp.beta - sm.beta) / (2 * h), 1e-7, 1e-6));
        CHECK(test::near(s.dGamma, (sp.gamma - sm.gamma) / (2 * h), 1e-7, 1e-6));
        CHECK(test::near(s.d2Beta, (sp.dBeta - sm.dBeta) / (2 * h), 1e-6, 1e-5));
        CHECK(test::near(s.d2Gamma, (sp.dGamma - sm.dGamma) / (2 * h), 1e-6, 1e-5));
        const auto g = pointOnAB(l, s, l.uG, l.vG), gp = pointOnAB(l, sp, l.uG, l.vG),
                   gm = pointOnAB(l, sm, l.uG, l.vG);
        CHECK(test::near(g.dx, (gp.x - gm.x) / (2 * h), 1e-7, 1e-6));
        CHECK(test::near(g.dy, (gp.y - gm.y) / (2 * h), 1e-7, 1e-6));
        CHECK(test::near(g.d2x, (gp.dx - gm.dx) / (2 * h), 1e-6, 1e-5));
        CHECK(test::near(g.d2y, (gp.dy - gm.dy) / (2 * h), 1e-6, 1e-5));
        const auto in = inertiaAt(l, s), ip = inertiaAt(l, sp), im = inertiaAt(l, sm);
        CHECK(test::near(in.dH, (ip.H - im.H) / (2 * h), 1e-6, 1e-5));
        CHECK(test::near(in.dyD, (ip.yD - im.yD) / (2 * h), 1e-7, 1e-6));
        CHECK(test::near(in.d2yD, (ip.dyD - im.dyD) / (2 * h), 1e-6, 1e-5));
        // J = ½ dI/dy_D (eq. 13).
        CHECK(test::near(in.J, 0.5 * (ip.I - im.I) / (ip.yD - im.yD), 1e-6, 1e-5));
        // k_D = d/dy_D of the frame's static force, F its value (eq. 15).
        const auto e = equivalentAt(l, a), ep = equivalentAt(l, a + h), em = equivalentAt(l, a - h);
        CHECK(test::near(e.k_D, -(ep.F - em.F) / (ip.yD - im.yD), 1e-5, 1e-5));
        CHECK(e.m_D == in.I);
    }
}

TEST_CASE("a loop that cannot close and an unreachable height give clear errors",
          "[core][linkage]") {
    Linkage l = exampleLinkage();
    std::string why;
    l.d = 5.0;
    CHECK_FALSE(solveFrame(l, 40 * kDeg, &why));
    CHECK(why.rfind("the loop cannot close at alpha = ", 0) == 0);
    const Linkage ok = exampleLinkage();
    CHECK_THROWS_AS(alphaForHeight(ok, 4.0), InputError);
    CHECK(validateLinkage(ok).empty());
}

TEST_CASE("the free nonlinear frame conserves its energy", "[core][linkage]") {
    Linkage l = exampleLinkage();
    l.c_O = 0.0;
    l.c_E = 0.0;
    const Equivalent e = equivalentAt(l, alphaForHeight(l, 1.9));
    FrameMotion m = frameEquilibrium(l, e.alpha0, 0.0);
    m.dAlpha = 0.2;  // a real swing, not a small one
    m.yE += 0.01;
    const double e0 = frameEnergy(l, m);
    double drift = 0.0;
    for (int i = 0; i < 4000; ++i) {
        m = stepNonlinearFrame(l, m, 0.0, 2.5e-4);
        drift = std::max(drift, std::abs(frameEnergy(l, m) - e0));
    }
    INFO("energy " << e0 << " J, largest drift " << drift << " J");
    CHECK(drift < 1e-8 * std::max(1.0, std::abs(e0)));
}

TEST_CASE("the linearized lumped model reproduces the nonlinear frame for small oscillations",
          "[core][linkage]") {
    Linkage l = exampleLinkage();
    l.c_O = 0.0;
    l.c_E = 0.0;
    for (double height : {1.6, 1.9, 2.2}) {
        const Equivalent e = equivalentAt(l, alphaForHeight(l, height));
        // The head pressed by the equivalent static force: the working point is an equilibrium.
        FrameMotion m = frameEquilibrium(l, e.alpha0, e.F);
        const double yD0 = inertiaAt(l, *solveFrame(l, e.alpha0)).yD, yE0 = m.yE;
        // 0.1 mm: the centrifugal term J ẏ_D² the linearization drops (eq. 14) shifts the frame
        // by J⟨ẏ²⟩/k_D, a relative error that grows with the amplitude (2 % at 1 mm).
        m.yE += 1e-4;
        // Linear: m_E ÿ_E = −k_E (y_E − y_D), m_D ÿ_D = −k_D y_D + k_E (y_E − y_D) (perturbations).
        double yE = 1e-4, vE = 0, yD = 0, vD = 0, worst = 0, peak = 0;
        const double dt = 2.5e-4;
        auto acc = [&](double ye, double yd, double& aE, double& aD) {
            aE = -l.k_E * (ye - yd) / l.m_E;
            aD = (-e.k_D * yd + l.k_E * (ye - yd)) / e.m_D;
        };
        for (int i = 0; i < 4000; ++i) {
            m = stepNonlinearFrame(l, m, e.F, dt);
            // RK4 on the linear model.
            double a1E, a1D, a2E, a2D, a3E, a3D, a4E, a4D;
            acc(yE, yD, a1E, a1D);
            acc(yE + 0.5 * dt * vE, yD + 0.5 * dt * vD, a2E, a2D);
            acc(yE + 0.5 * dt * (vE + 0.5 * dt * a1E), yD + 0.5 * dt * (vD + 0.5 * dt * a1D), a3E,
                a3D);
            (void)a3E;
            // (a compact RK4 on y'' = a(y): use the standard form below)
            const double k1y = vE, k1v = a1E, k1yd = vD, k1vd = a1D;
            acc(yE + 0.5 * dt * k1y, yD + 0.5 * dt * k1yd, a2E, a2D);
            const double k2y = vE + 0.5 * dt * k1v, k2v = a2E, k2yd = vD + 0.5 * dt * k1vd,
                         k2vd = a2D;
            acc(yE + 0.5 * dt * k2y, yD + 0.5 * dt * k2yd, a3E, a3D);
            const double k3y = vE + 0.5 * dt * k2v, k3v = a3E, k3yd = vD + 0.5 * dt * k2vd,
                         k3vd = a3D;
            acc(yE + dt * k3y, yD + dt * k3yd, a4E, a4D);
            const double k4y = vE + dt * k3v, k4v = a4E, k4yd = vD + dt * k3vd, k4vd = a4D;
            yE += dt / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
            vE += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
            yD += dt / 6 * (k1yd + 2 * k2yd + 2 * k3yd + k4yd);
            vD += dt / 6 * (k1vd + 2 * k2vd + 2 * k3vd + k4vd);
            const double yDnl = inertiaAt(l, *solveFrame(l, m.alpha)).yD - yD0;
            worst = std::max(worst, std::abs((m.yE - yE0) - yE));
            worst = std::max(worst, std::abs(yDnl - yD));
            peak = std::max(peak, std::abs(yE));
        }
        INFO("height " << height << " m: m_D " << e.m_D << " kg, k_D " << e.k_D << " N/m, F " << e.F
                       << " N; largest difference " << worst << " m of " << peak << " m");
        CHECK(worst < 0.01 * peak);
    }
}

TEST_CASE("the nonlinear frame runs as a pantograph of the dynamic solver",
          "[core][linkage][dynamics]") {
    auto l = std::make_shared<Linkage>(exampleLinkage());
    for (double height : {1.6, 1.9, 2.2}) {
        const Equivalent e = equivalentAt(*l, alphaForHeight(*l, height));
        SimulationCase c = en50318ShortLine(250.0);
        c.train[0].type = lumpedPantograph(*l, e);
        const auto linear = dynamics::runSimulation(c);
        c.train[0].type.linkage = l;
        c.train[0].type.linkageAlpha0 = e.alpha0;
        const auto nonlinear = dynamics::runSimulation(c);
        const auto &a = linear.pantographs[0].totalStats, &b = nonlinear.pantographs[0].totalStats;
        INFO("height " << height << " m: linearized Fm " << a.mean << " σ " << a.sigma << " max "
                       << a.max << "; nonlinear Fm " << b.mean << " σ " << b.sigma << " max "
                       << b.max);
        CHECK(test::near(b.mean, a.mean, 0.0, 0.02));
        CHECK(test::near(b.sigma, a.sigma, 0.0, 0.10));
        CHECK(std::abs(b.sigma - a.sigma) > 1e-6);  // the frame's nonlinearity is felt
        // The start is the pressed equilibrium of the nonlinear frame too: its first step moves
        // the force as the linearized model's does (no extra transient).
        const auto& fl = linear.pantographs[0].totalForce;
        const auto& fn = nonlinear.pantographs[0].totalForce;
        CHECK(test::near(fn[1] - fn[0], fl[1] - fl[0], 0.05));
    }
}
