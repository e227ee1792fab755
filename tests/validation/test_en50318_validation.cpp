// The EN 50318:2002 reference case at 250 and 300 km/h with both integrators: every quantity
// inside the accepted range and within tolerance of the code-to-code values; the implicit and
// explicit statistics within 2 % of each other. (Release build; labelled slow.)
#include <catch2/catch.hpp>
#include <map>

#include "dynamics/simulation.hpp"
#include "model/reference_cases.hpp"
#include "post/en50318_check.hpp"

using namespace catenaria;

TEST_CASE("EN 50318:2002 reference case validates with both integrators",
          "[core][slow][validation]") {
    for (double speed : {250.0, 300.0}) {
        std::map<std::string, double> implicitValues;
        for (Integrator integ : {Integrator::Implicit, Integrator::Explicit}) {
            SimulationCase c = en50318Case(speed);
            c.solver.integrator = integ;
            if (integ == Integrator::Explicit)
                c.solver.timeStep = 0.0;  // 0.9 × stable limit
            c.solver.snapshotRate = 0.0;
            const auto r = dynamics::runSimulation(c);
            for (const auto& m : post::en50318Metrics(r, speed)) {
                INFO(speed << " km/h, " << (integ == Integrator::Implicit ? "implicit" : "explicit")
                           << ": " << m.name << " = " << m.value << " (range " << m.min << "–"
                           << m.max << ", code-to-code " << m.reference << " ± " << m.tolerance
                           << ")");
                CHECK(m.pass);
                CHECK(m.agrees);
                if (integ == Integrator::Implicit) {
                    implicitValues[m.name] = m.value;
                } else if (m.name != "loss_percent") {
                    const double a = implicitValues[m.name];
                    // Within 2 % (the near-zero Fm − 3σ at 300 km/h: within 2 % of Fm).
                    const double scale =
                        m.name == "stat_min_N" ? implicitValues["mean_N"] : std::abs(a);
                    CHECK(std::abs(m.value - a) <= 0.02 * scale);
                }
            }
        }
    }
}
