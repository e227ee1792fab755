// The moving window of long lines (dynamics/moving_window.hpp): a window longer than the line
// is the full model bit for bit; a short one moves along the line and gives the full model's
// statistics; the wave rule's lengths; bad options refused naming the field.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "dynamics/moving_window.hpp"
#include "dynamics/simulation.hpp"
#include "dynamics/time_integrator.hpp"
#include "model/reference_cases.hpp"
#include "model/validation.hpp"
#include "support/approx.hpp"

using namespace catenaria;

namespace {

// The EN 50318 line, `spans` spans, two pantographs 20 m apart at 250 km/h, 1 ms steps.
SimulationCase twoPantographLine(int spans) {
    SimulationCase c = en50318ShortLine(250.0, spans);
    c.train.push_back(TrainPantograph{c.train[0].type, 20.0});
    c.operation.startX = 30.0;
    c.solver.timeStep = 1e-3;
    return c;
}

// The factorization chosen by a fixed order (not by timing) for the scope: bit-for-bit runs.
struct FixedFactorChoice {
    bool before = dynamics::timedFactorChoice();
    FixedFactorChoice() { dynamics::setTimedFactorChoice(false); }
    ~FixedFactorChoice() { dynamics::setTimedFactorChoice(before); }
};

}  // namespace

TEST_CASE("a moving window longer than the line is the full model, bit for bit",
          "[core][dynamics]") {
    const FixedFactorChoice fixed;
    SimulationCase c = twoPantographLine(4);
    const auto full = dynamics::runSimulation(c);
    c.solver.movingWindow = {true, 1e4, 1e4, 0.05};
    const auto win = dynamics::runSimulation(c);
    REQUIRE(win.integratedDofs == full.dofs);
    REQUIRE(win.windowMoves == 0);
    REQUIRE(win.steps == full.steps);
    for (std::size_t p = 0; p < full.pantographs.size(); ++p) {
        REQUIRE(win.pantographs[p].totalForce == full.pantographs[p].totalForce);
        // The wire height under the head is summed in another order (through the window's
        // index map): equal to round-off, NaN where the pantograph is off the line in both.
        const auto &hw = win.pantographs[p].contactHeight, &hf = full.pantographs[p].contactHeight;
        REQUIRE(hw.size() == hf.size());
        for (std::size_t k = 0; k < hf.size(); ++k)
            REQUIRE((std::isnan(hw[k]) ? std::isnan(hf[k]) : test::near(hw[k], hf[k], 1e-12)));
    }
    REQUIRE(win.supportUplift == full.supportUplift);
}

TEST_CASE("a short moving window gives the full model's statistics on a longer line",
          "[core][dynamics]") {
    SimulationCase c = twoPantographLine(8);
    const auto full = dynamics::runSimulation(c);
    // 120 m each side: the window holds 6 of the 8 spans at most and moves with the train.
    c.solver.movingWindow = {true, 120.0, 120.0, 0.05};
    const auto win = dynamics::runSimulation(c);
    CHECK(win.windowMoves >= 5);
    CHECK(win.integratedDofs < 0.8 * full.dofs);
    for (std::size_t p = 0; p < full.pantographs.size(); ++p) {
        const auto& a = win.pantographs[p].totalStats;
        const auto& b = full.pantographs[p].totalStats;
        INFO("pantograph " << p + 1 << ": sigma " << a.sigma << " / " << b.sigma << " N, mean "
                           << a.mean << " / " << b.mean << " N");
        // σ to 1 % (measured 0.4 %), Fm to 0.5 N (0.03 N); the extremes are single filtered
        // samples near the line's ends, where the full model's end reflections differ: 0.1 σ.
        CHECK(test::near(a.sigma, b.sigma, 0.0, 0.01));
        CHECK(test::near(a.mean, b.mean, 0.5));
        CHECK(test::near(a.max, b.max, 0.1 * b.sigma));
        CHECK(test::near(a.min, b.min, 0.1 * b.sigma));
    }
    // The first supports left the window: their uplift is frozen from then on.
    REQUIRE(win.supportIntegratedUntil.size() == win.supportX.size());
    const int second = 1;
    const double left = win.supportIntegratedUntil[second];
    REQUIRE(std::isfinite(left));
    const auto& samples = win.supportUplift[second];
    const auto& times = win.time;
    double frozen = std::nan("");
    for (std::size_t k = 0; k < win.outputIndex.size(); ++k) {
        if (times[win.outputIndex[k]] < left)
            continue;
        if (std::isnan(frozen))
            frozen = samples[k];
        REQUIRE(samples[k] == frozen);
    }
    // and its largest uplift (while the train passed it) is the full model's.
    double maxWin = 0.0, maxFull = 0.0;
    for (double u : samples)
        maxWin = std::max(maxWin, u);
    for (double u : full.supportUplift[second])
        maxFull = std::max(maxFull, u);
    CHECK(test::near(maxWin, maxFull, 2e-4));
}

TEST_CASE("the wave rule's window lengths", "[core][dynamics]") {
    SimulationCase c = en50318Case(250.0);
    const auto& cat = c.catenaries[0];
    const double cw = std::sqrt(cat.contactWire.tension / cat.contactWire.type.linearMass);
    const double mw = std::sqrt(cat.messengerWire.tension / cat.messengerWire.type.linearMass);
    c.solver.movingWindow.attenuation = 0.1;
    const auto l1 = dynamics::windowLengths(c);
    CHECK(l1.waveSpeed == Approx(std::max(cw, mw)));
    CHECK(l1.ahead == Approx(l1.behind));
    // The round trip 2Lc/(c² − v²) at the decay rate σ leaves the fraction ε.
    const double v = c.operation.speed, s = l1.waveSpeed;
    CHECK(std::exp(-l1.decayRate * 2.0 * l1.ahead * s / (s * s - v * v)) == Approx(0.1));
    // L ∝ ln(1/ε).
    c.solver.movingWindow.attenuation = 0.01;
    CHECK(dynamics::windowLengths(c).ahead == Approx(2.0 * l1.ahead));
    // A train as fast as the fastest wave: no wave comes back, no length.
    c.operation.speed = 1.01 * l1.waveSpeed;
    CHECK(dynamics::windowLengths(c).ahead == 0.0);
    // Explicit lengths win.
    c.solver.movingWindow.ahead = 75.0;
    CHECK(dynamics::windowLengths(c).ahead == 75.0);
}

TEST_CASE("bad moving-window options are refused naming the field", "[core][dynamics]") {
    auto problems = [](auto edit) {
        SimulationCase c = en50318ShortLine(250.0);
        c.solver.movingWindow.enabled = true;
        edit(c);
        return validateCase(c);
    };
    auto one = [](const std::vector<std::string>& p, const char* field) {
        REQUIRE(p.size() == 1);
        CHECK(p[0].find(field) != std::string::npos);
        CHECK(std::count(p[0].begin(), p[0].end(), '.') <= 2);  // one sentence (and a decimal)
    };
    one(problems([](SimulationCase& c) { c.solver.movingWindow.ahead = -1.0; }), "ahead_m");
    one(problems([](SimulationCase& c) { c.solver.movingWindow.behind = std::nan(""); }),
        "behind_m");
    one(problems([](SimulationCase& c) { c.solver.movingWindow.attenuation = 1.0; }),
        "attenuation");
    one(problems([](SimulationCase& c) {
            c.solver.integrator = Integrator::Explicit;
            c.solver.timeStep = 0.0;
        }),
        "the moving window needs the implicit integrator");
    CHECK(problems([](SimulationCase&) {}).empty());
}
