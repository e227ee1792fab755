// Geometry deviations of a Monte Carlo sample (core/study/geometry_deviations): zero amplitudes
// give the design bit for bit; each error lands where the model says; the dispersion of σ grows
// with the irregularity's amplitude.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "dynamics/simulation.hpp"
#include "dynamics/time_integrator.hpp"
#include "fem/catenary_mesh.hpp"
#include "model/reference_cases.hpp"
#include "model/validation.hpp"
#include "study/geometry_deviations.hpp"
#include "study/irregularity.hpp"
#include "study/random_stream.hpp"
#include "study/study_statistics.hpp"

using namespace catenaria;
using namespace catenaria::study;

namespace {

IrregularityPsd irregularity(double rms) {
    IrregularityPsd p;
    p.form = IrregularityPsd::Form::PowerLaw;
    p.referencePsd = 1e-4;
    p.referenceWavelength = 60.0;
    p.exponent = 3.0;
    p.minWavelength = 30.0;
    p.maxWavelength = 240.0;
    p.rms = rms;
    p.components = 100;
    return p;
}

// The fixed factorization choice for one test (restored after it).
struct ReproducibleFactor {
    ReproducibleFactor() { dynamics::setTimedFactorChoice(false); }
    ~ReproducibleFactor() { dynamics::setTimedFactorChoice(true); }
};

DeviationModel zeroModel() {
    DeviationModel m;
    m.dropperLengthSigma = 0.0;
    m.dropperPositionSigma = 0.0;
    m.supportHeightSigma = 0.0;
    m.irregularity = irregularity(0.0);
    m.realization = Realization::DesignedHeights;
    return m;
}

}  // namespace

TEST_CASE("designed heights: zero deviations give the design's heights bit for bit",
          "[core][study]") {
    const SimulationCase base = en50318ShortLine(300.0, 4);
    const SimulationCase dev = applyDeviations(base, zeroModel(), 99, 3);
    const Catenary& a = base.catenaries[0];
    const Catenary& b = dev.catenaries[0];
    for (std::size_t s = 0; s < a.spans.size(); ++s) {
        CHECK(b.spans[s].start.contactHeight == a.spans[s].start.contactHeight);
        for (std::size_t d = 0; d < a.spans[s].droppers.size(); ++d) {
            REQUIRE(b.spans[s].droppers[d].contactHeight.has_value());
            CHECK(*b.spans[s].droppers[d].contactHeight == fem::designedDropperHeight(a, s, d));
            CHECK(b.spans[s].droppers[d].position == a.spans[s].droppers[d].position);
        }
    }
    CHECK(b.lastSupport.contactHeight == a.lastSupport.contactHeight);
}

TEST_CASE("designed heights: a zero-amplitude sample runs exactly as the deterministic case",
          "[core][study]") {
    SimulationCase base = en50318ShortLine(300.0, 4);
    base.solver.maxElementLength = 0.5;
    base.solver.timeStep = 1e-3;
    const ReproducibleFactor reproducible;  // a timed choice may pick another backend
    const auto r0 = dynamics::runSimulation(base);
    const auto r1 = dynamics::runSimulation(applyDeviations(base, zeroModel(), 99, 3));
    REQUIRE(r0.pantographs[0].totalForce.size() == r1.pantographs[0].totalForce.size());
    CHECK(r0.pantographs[0].totalForce == r1.pantographs[0].totalForce);
    for (Statistic s : allStatistics())
        CHECK(statisticValue(r0, 0, s) == statisticValue(r1, 0, s));
}

TEST_CASE("dropper-length and support errors change the designed heights as modelled",
          "[core][study]") {
    const SimulationCase base = en50318ShortLine(300.0, 4);
    DeviationModel m;
    m.dropperLengthSigma = 0.004;
    m.supportHeightSigma = 0.01;
    m.realization = Realization::DesignedHeights;
    RealizedDeviations rd;
    const SimulationCase dev = applyDeviations(base, m, 7, 2, &rd);
    // The same draws, replayed: h = h_design − ε + (1 − ξ) δ_a + ξ δ_b.
    RandomStream len(7, 2, DeviationKind::DropperLength), sup(7, 2, DeviationKind::SupportHeight);
    const Catenary& a = base.catenaries[0];
    std::vector<double> delta;
    for (std::size_t i = 0; i <= a.spans.size(); ++i)
        delta.push_back(0.01 * sup.gaussian());
    for (std::size_t s = 0; s < a.spans.size(); ++s) {
        CHECK(dev.catenaries[0].support(s).contactHeight == a.support(s).contactHeight + delta[s]);
        for (std::size_t d = 0; d < a.spans[s].droppers.size(); ++d) {
            const double xi = a.spans[s].droppers[d].position / a.spans[s].length;
            const double expected = fem::designedDropperHeight(a, s, d) - 0.004 * len.gaussian() +
                                    (1 - xi) * delta[s] + xi * delta[s + 1];
            CHECK(*dev.catenaries[0].spans[s].droppers[d].contactHeight ==
                  Approx(expected).margin(1e-15));
        }
    }
    CHECK(rd.dropperHeightRms > 0.002);
    CHECK(rd.dropperHeightRms < 0.03);
    CHECK(validateCase(dev).empty());
}

TEST_CASE("a position error that moves a dropper out of order is refused in one sentence",
          "[core][study]") {
    DeviationModel m;
    m.dropperPositionSigma = 5.0;
    try {
        applyDeviations(en50318ShortLine(300.0, 4), m, 1, 0);
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        const std::string s = e.what();
        CHECK(s.find("dropper_position_sigma_m") != std::string::npos);
        CHECK(s.find("in sample 1") != std::string::npos);
    }
}

TEST_CASE("the dispersion of sigma grows with the irregularity's amplitude", "[core][study]") {
    // A short line, coarse mesh: 6 samples at each of three amplitudes, the same phases (common
    // random numbers), so only the amplitude differs.
    SimulationCase base = en50318ShortLine(300.0, 4);
    base.solver.maxElementLength = 0.5;
    base.solver.timeStep = 1e-3;
    const ReproducibleFactor reproducible;
    std::vector<double> spread, range;
    for (double rms : {0.0, 0.002, 0.005}) {
        DeviationModel m;
        m.irregularity = irregularity(rms);
        m.realization = Realization::DesignedHeights;
        std::vector<double> sigmas;
        for (int s = 0; s < 6; ++s)
            sigmas.push_back(statisticValue(
                dynamics::runSimulation(applyDeviations(base, m, 11, s)), 0, Statistic::Sigma));
        double mean = 0, var = 0;
        for (double v : sigmas)
            mean += v / sigmas.size();
        for (double v : sigmas)
            var += (v - mean) * (v - mean) / (sigmas.size() - 1);
        INFO("rms " << rms << " m: mean sigma " << mean << " N, dispersion " << std::sqrt(var));
        spread.push_back(std::sqrt(var));
        range.push_back(*std::max_element(sigmas.begin(), sigmas.end()) -
                        *std::min_element(sigmas.begin(), sigmas.end()));
    }
    CHECK(range[0] == 0.0);  // no amplitude: every sample is the design, bit for bit
    CHECK(spread[1] > 0.1);  // N
    CHECK(spread[2] > 1.5 * spread[1]);
}
