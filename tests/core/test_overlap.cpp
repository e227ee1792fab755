// Two catenaries with overlapped spans (paper sections 1, 2, 4; eq. 2, 17–18).
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "dynamics/simulation.hpp"
#include "dynamics/system.hpp"
#include "dynamics/time_integrator.hpp"
#include "model/reference_cases.hpp"
#include "model/validation.hpp"
#include "support/approx.hpp"

using namespace catenaria;

namespace {

// Contact forces of the pressed static equilibrium with the (single) pantograph at x.
std::vector<double> staticForces(const SimulationCase& c, double x) {
    const auto st = statics::solveLineStatics(c);
    const dynamics::System sys(c, st, MassMatrix::Consistent);
    dynamics::ContactProvider contacts = [&](double, std::vector<dynamics::NonlinearElement>& out) {
        out.resize(2);
        for (int j = 0; j < 2; ++j)
            if (!sys.contactElement(0, j, x, out[j])) {
                out[j].b.index = {sys.pantographs()[0].first};
                out[j].b.value = {1.0};
                out[j].law = {dynamics::LawKind::Penalty, 0.0, 1e300};
            }
    };
    std::vector<double> f;
    dynamics::staticEquilibrium(sys, contacts, &f);
    return f;
}

double meanForce(const dynamics::PantographSeries& p, double a, double b) {
    double s = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.position.size(); ++i)
        if (p.position[i] >= a && p.position[i] <= b)
            s += p.totalFiltered[i], ++n;
    return s / n;
}

// Wavelength (m) of the strongest component of the filtered force between 20 and 200 m.
double dominantWavelength(const dynamics::PantographSeries& p, double a, double b) {
    std::vector<double> x, f;
    for (std::size_t i = 0; i < p.position.size(); ++i)
        if (p.position[i] >= a && p.position[i] <= b)
            x.push_back(p.position[i]), f.push_back(p.totalFiltered[i]);
    double mean = 0.0;
    for (double v : f)
        mean += v / f.size();
    double best = 0.0, bestLambda = 0.0;
    for (double lambda = 20.0; lambda <= 200.0; lambda += 0.25) {
        std::complex<double> s = 0.0;
        for (std::size_t i = 0; i < f.size(); ++i)
            s += (f[i] - mean) *
                 std::exp(std::complex<double>(0.0, -2.0 * std::numbers::pi * x[i] / lambda));
        if (std::abs(s) > best)
            best = std::abs(s), bestLambda = lambda;
    }
    return bestLambda;
}

}  // namespace

TEST_CASE("a symmetric overlap shares the force symmetrically at its centre", "[core][overlap]") {
    // 4 + 4 spans, overlap 120–240 m, centre support at 180 m; mirror-symmetric about it.
    const SimulationCase c = overlapCase(4, 2, 0.3, 1, 0.0, 250.0);
    REQUIRE(validateCase(c).empty());
    const auto centre = staticForces(c, 180.0);
    INFO("at the centre: " << centre[0] << " N and " << centre[1] << " N");
    CHECK(test::near(centre[0], centre[1], 1e-6, 1e-8));
    CHECK(centre[0] > 40.0);
    for (double d : {2.5, 5.0, 10.0}) {
        const auto left = staticForces(c, 180.0 - d), right = staticForces(c, 180.0 + d);
        INFO("d = " << d << ": " << left[0] << "/" << left[1] << " vs " << right[0] << "/"
                    << right[1]);
        CHECK(test::near(left[0], right[1], 1e-6, 1e-8));
        CHECK(test::near(left[1], right[0], 1e-6, 1e-8));
    }
    // Before the overlap only the outgoing wire is touched, after it only the incoming one.
    CHECK(staticForces(c, 100.0)[1] == 0.0);
    CHECK(staticForces(c, 260.0)[0] == 0.0);
}

TEST_CASE("the summed contact force keeps its mean through the overlap", "[core][overlap]") {
    SimulationCase c = overlapCase(6, 2, 0.3, 1, 0.0, 250.0);  // overlap 240–360 m
    c.solver.snapshotRate = 0.0;
    const auto r = dynamics::runSimulation(c);
    const auto& p = r.pantographs[0];
    const double inside = meanForce(p, 240.0, 360.0);
    const double before = meanForce(p, 120.0, 240.0), after = meanForce(p, 360.0, 480.0);
    INFO("mean before " << before << ", in the overlap " << inside << ", after " << after << " N");
    CHECK(test::near(inside, before, 0.0, 0.03));
    CHECK(test::near(inside, after, 0.0, 0.03));
    // Both wires carry force in the overlap, and the transfer makes no spike of its own: the
    // largest summed force in the overlap stays below the largest outside it plus 10 %.
    double maxIn = 0.0, maxOut = 0.0;
    for (std::size_t i = 0; i < p.position.size(); ++i) {
        const double x = p.position[i];
        if (x >= 240.0 && x <= 360.0)
            maxIn = std::max(maxIn, p.totalFiltered[i]);
        if ((x >= 60.0 && x < 240.0) || (x > 360.0 && x <= 540.0))
            maxOut = std::max(maxOut, p.totalFiltered[i]);
    }
    INFO("largest filtered force in the overlap " << maxIn << " N, outside " << maxOut << " N");
    CHECK(maxIn < 1.1 * maxOut);
    CHECK(p.contacts[0].stats.mean > 0.0);
}

TEST_CASE("a pantograph that never reaches the overlap sees a single catenary", "[core][overlap]") {
    SimulationCase two = overlapCase(6, 2, 0.3, 1, 0.0, 250.0);
    two.operation = {kmhToMs(250.0), 10.0, 200.0};
    two.evaluation = {60.0, 180.0, 20.0, {60.0, 120.0, 180.0}};
    two.solver.snapshotRate = 0.0;
    SimulationCase one = two;
    one.catenaries.resize(1);
    one.train[0].type.contactElements.resize(1);
    const auto a = dynamics::runSimulation(two), b = dynamics::runSimulation(one);
    REQUIRE(a.pantographs[0].totalForce.size() == b.pantographs[0].totalForce.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.pantographs[0].totalForce.size(); ++i)
        worst = std::max(worst,
                         std::abs(a.pantographs[0].totalForce[i] - b.pantographs[0].totalForce[i]));
    INFO("largest difference " << worst << " N");
    CHECK(worst < 1e-6);
    CHECK(a.pantographs[0].contacts[1].stats.mean == 0.0);
}

TEST_CASE("the span length sets the periodicity of the contact force", "[core][overlap]") {
    for (double span : {50.0, 60.0, 72.0}) {
        SimulationCase c = en50318Case(250.0);
        for (auto& s : c.catenaries[0].spans) {
            s.length = span;
            for (auto& d : s.droppers)
                d.position *= span / 60.0;
        }
        c.operation.endX = 10.0 * span - 10.0;
        c.evaluation = {2.0 * span, 8.0 * span, 20.0, {}};
        c.solver.maxElementLength = 0.5;
        c.solver.snapshotRate = 0.0;
        const auto r = dynamics::runSimulation(c);
        const double lambda = dominantWavelength(r.pantographs[0], 2.0 * span, 8.0 * span);
        INFO("spans of " << span << " m: dominant wavelength " << lambda << " m");
        CHECK(test::near(lambda, span, 0.03 * span));
    }
}

TEST_CASE("overlap geometry errors name what is wrong", "[core][overlap][validation]") {
    SECTION("supports that do not coincide") {
        SimulationCase c = overlapCase(4, 2, 0.3, 1, 0.0, 250.0);
        c.catenaries[1].spans[0].length = 55.0;
        c.catenaries[1].spans[0].droppers.pop_back();
        const auto p = validateCase(c);
        REQUIRE(!p.empty());
        CHECK(p.front() ==
              "overlap: support 2 of catenary 2 (x = 175 m) does not coincide with a "
              "support of catenary 1.");
    }
    SECTION("a contact wire out of working height outside the overlap") {
        SimulationCase c = overlapCase(4, 2, 0.3, 1, 0.0, 250.0);
        c.catenaries[1].spans[3].start.contactHeight += 0.4;
        const auto p = validateCase(c);
        REQUIRE(!p.empty());
        CHECK(p.front() ==
              "catenary 2, support 4: the contact wire is 5.7 m high outside the "
              "overlap, away from the working height 5.3 m.");
    }
    SECTION("one contact element on a two-wire line") {
        SimulationCase c = overlapCase(4, 2, 0.3, 1, 0.0, 250.0);
        c.train[0].type.contactElements.resize(1);
        const auto p = validateCase(c);
        REQUIRE(!p.empty());
        CHECK(p.front().rfind("pantograph 1: a line of two catenaries needs two contact elements",
                              0) == 0);
    }
}
