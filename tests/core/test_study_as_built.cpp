// Monte Carlo as built (issue 23): length errors on the cut lengths, support errors on the
// supports, the irregularity in the drawing the droppers are cut for; slack droppers counted.
#include <catch2/catch.hpp>
#include <cmath>

#include "dynamics/simulation.hpp"
#include "fem/catenary_mesh.hpp"
#include "model/reference_cases.hpp"
#include "model/validation.hpp"
#include "statics/catenary_statics.hpp"
#include "statics/line_statics.hpp"
#include "study/geometry_deviations.hpp"
#include "study/random_stream.hpp"
#include "support/approx.hpp"

using namespace catenaria;
using namespace catenaria::study;

namespace {

IrregularityPsd irregularity(double rms) {
    IrregularityPsd p;
    p.form = IrregularityPsd::Form::PowerLaw;
    p.referencePsd = 1e-4;
    p.referenceWavelength = 60.0;
    p.exponent = 3.0;
    p.minWavelength = 15.0;
    p.maxWavelength = 240.0;
    p.rms = rms;
    return p;
}

}  // namespace

TEST_CASE("as built: cut lengths are the drawing's lengths plus the length errors",
          "[core][study][asbuilt]") {
    const SimulationCase base = en50318ShortLine(300.0, 4);
    DeviationModel m;
    m.dropperLengthSigma = 0.004;
    const SimulationCase dev = applyDeviations(base, m, 7, 2);
    CHECK(usesAsBuiltStatics(dev));
    const fem::CatenaryMesh mesh(base.catenaries[0], base.solver.maxElementLength);
    const auto design = statics::designCatenary(mesh, "catenary 1");
    RandomStream len(7, 2, DeviationKind::DropperLength);
    for (std::size_t i = 0; i < mesh.droppers().size(); ++i) {
        const auto& d = mesh.droppers()[i];
        const auto& dr = dev.catenaries[0].spans[d.span].droppers[d.index];
        REQUIRE(dr.cutLength.has_value());
        CHECK(test::near(*dr.cutLength, design.droppers[i].length + 0.004 * len.gaussian(), 1e-12));
        // The drawing is left as designed (no irregularity, no support errors here).
        CHECK(test::near(*dr.contactHeight, d.designHeight, 1e-12));
    }
    CHECK(validateCase(dev).empty());
}

TEST_CASE("as built: zero amplitudes run as the deterministic case", "[core][study][asbuilt]") {
    SimulationCase base = en50318ShortLine(300.0, 4);
    base.solver.maxElementLength = 0.5;
    base.solver.timeStep = 1e-3;
    DeviationModel m;
    m.dropperLengthSigma = 0.0;
    m.supportHeightSigma = 0.0;
    m.irregularity = irregularity(0.0);
    const SimulationCase dev = applyDeviations(base, m, 99, 3);
    const auto st = statics::solveLineStatics(dev);
    CHECK(st.catenaries[0].check.asBuilt);
    CHECK(st.catenaries[0].check.slackDroppers == 0);
    CHECK(st.catenaries[0].check.maxHeightError < 1e-9);
    const auto r0 = dynamics::runSimulation(base);
    const auto r1 = dynamics::runSimulation(dev);
    for (Statistic s : allStatistics())
        CHECK(test::near(statisticValue(r1, 0, s), statisticValue(r0, 0, s), 1e-6));
}

TEST_CASE("as built: realistic tolerances on the EN 50318 line are hung, not refused",
          "[core][study][asbuilt]") {
    // Issue 23: dropper length sigma 4 mm with a 10 mm irregularity over 15–240 m does not
    // run on the EN 50318 line with the designed-heights realization.
    const SimulationCase base = en50318Case(300.0);
    DeviationModel m;
    m.dropperLengthSigma = 0.004;
    m.irregularity = irregularity(0.010);
    int refusedDesigned = 0, slackSamples = 0;
    for (int s = 0; s < 8; ++s) {
        const SimulationCase dev = applyDeviations(base, m, 20261223, s);
        const auto st = statics::solveLineStatics(dev);  // must not throw
        const auto& chk = st.catenaries[0].check;
        CHECK(chk.residual < 1e-9);
        slackSamples += chk.slackDroppers > 0;
        DeviationModel old = m;
        old.realization = Realization::DesignedHeights;
        try {
            statics::solveLineStatics(applyDeviations(base, old, 20261223, s));
        } catch (const InputError&) {
            ++refusedDesigned;
        }
    }
    INFO("designed-heights realization refused " << refusedDesigned << " of 8; as built, "
                                                 << slackSamples << " samples with slack droppers");
    CHECK(refusedDesigned > 0);
}

TEST_CASE("as built: a dropper length error moves the wire by less than itself",
          "[core][study][asbuilt]") {
    const SimulationCase base = en50318Case(300.0);
    DeviationModel m;
    m.dropperLengthSigma = 0.004;
    const SimulationCase built = applyDeviations(base, m, 5, 0);
    DeviationModel old = m;
    old.realization = Realization::DesignedHeights;
    const SimulationCase heights = applyDeviations(base, old, 5, 0);
    const auto a = statics::solveLineStatics(built);
    const auto b = statics::solveLineStatics(heights);
    // rms of the contact wire's deviation from the drawing at the droppers.
    double ra = 0.0, rb = 0.0;
    const auto& ca = a.catenaries[0];
    const auto& cb = b.catenaries[0];
    for (std::size_t i = 0; i < ca.mesh->droppers().size(); ++i) {
        const auto& d = ca.mesh->droppers()[i];
        const double design = fem::designedDropperHeight(base.catenaries[0], d.span, d.index);
        const int dof = fem::fullIndex(d.node, fem::Wire::Contact, false);
        ra += std::pow(ca.design.staticState[dof] - design, 2);
        rb += std::pow(cb.design.staticState[dof] - design, 2);
    }
    const double ratio = std::sqrt(ra / rb);
    INFO("as built / designed heights, rms deviation of the contact wire: " << ratio);
    CHECK(ratio > 0.3);
    CHECK(ratio < 0.7);
}
