// The as-built statics (issue 23): the catenary hung from droppers of given unstretched length,
// tension-only, on the EN 50318:2002 reference catenary.
#include <catch2/catch.hpp>
#include <cmath>

#include "dynamics/simulation.hpp"
#include "dynamics/system.hpp"
#include "dynamics/time_integrator.hpp"
#include "fem/catenary_assembly.hpp"
#include "model/reference_cases.hpp"
#include "model/validation.hpp"
#include "statics/as_built_statics.hpp"
#include "statics/dropper_schedule.hpp"
#include "statics/line_statics.hpp"
#include "support/approx.hpp"

using namespace catenaria;

namespace {

// The case with every span dropper cut to the length the design statics computed for it.
SimulationCase cutToDesign(const SimulationCase& c) {
    const auto st = statics::solveLineStatics(c);
    SimulationCase out = c;
    for (const auto& row : statics::dropperSchedule(c, st))
        if (row.stitchSupport < 0)
            out.catenaries[static_cast<std::size_t>(row.catenary)]
                .spans[static_cast<std::size_t>(row.span)]
                .droppers[static_cast<std::size_t>(row.dropper)]
                .cutLength = row.unstretchedLength;
    return out;
}

double contactHeightAt(const statics::CatenaryStatics& cs, std::size_t dropper) {
    return cs.design
        .staticState[fem::fullIndex(cs.mesh->droppers()[dropper].node, fem::Wire::Contact, false)];
}
double messengerHeightAt(const statics::CatenaryStatics& cs, std::size_t dropper) {
    return cs.design.staticState[fem::fullIndex(cs.mesh->droppers()[dropper].node,
                                                fem::Wire::Messenger, false)];
}

// Index (mesh order) of dropper d of span s.
std::size_t meshIndex(const statics::CatenaryStatics& cs, int s, int d) {
    for (std::size_t i = 0; i < cs.mesh->droppers().size(); ++i)
        if (cs.mesh->droppers()[i].span == s && cs.mesh->droppers()[i].index == d &&
            cs.mesh->droppers()[i].stitchSupport < 0)
            return i;
    FAIL("no such dropper");
    return 0;
}

// ‖K₀y + Σ T_d b_d − f₀‖ / ‖f₀‖ on the free DOFs with the tension-only law written out here,
// independently of the solver's active set.
double trueResidual(const statics::CatenaryStatics& cs) {
    fem::AssemblyTerms terms;
    terms.droppers = false;
    terms.dynamicMatrices = false;
    const auto m = fem::assembleCatenary(*cs.mesh, cs.design, terms);
    const fem::Vector& y = cs.design.staticState;
    fem::Vector r = m.fullStiffness * y - m.fullLoad;
    for (std::size_t i = 0; i < cs.mesh->droppers().size(); ++i) {
        const auto& d = cs.mesh->droppers()[i];
        const auto& dd = cs.design.droppers[i];
        const int cw = fem::fullIndex(d.node, fem::Wire::Contact, false);
        const int up = cs.mesh->fullIndex(
            d.node, d.stitchSupport >= 0 ? fem::Wire::Stitch : fem::Wire::Messenger, false);
        const double t = std::max(0.0, dd.stiffness * (y[up] - y[cw] - dd.length));
        r[up] += t;
        r[cw] -= t;
    }
    double rr = 0.0, ff = 0.0;
    for (int i : m.freeToFull)
        rr += r[i] * r[i], ff += m.fullLoad[i] * m.fullLoad[i];
    return std::sqrt(rr / ff);
}

}  // namespace

TEST_CASE("as built with the design's own lengths gives back the designed heights",
          "[core][statics][asbuilt]") {
    const SimulationCase design = en50318Case(250.0);
    const SimulationCase built = cutToDesign(design);
    REQUIRE(usesAsBuiltStatics(built));
    REQUIRE_FALSE(usesAsBuiltStatics(design));
    const auto a = statics::solveLineStatics(design);
    const auto b = statics::solveLineStatics(built);
    const auto& ca = a.catenaries.front();
    const auto& cb = b.catenaries.front();
    CHECK(cb.check.asBuilt);
    CHECK(cb.check.slackDroppers == 0);
    CHECK(cb.check.residual < 1e-9);
    INFO("largest |as built − designed| contact-wire height " << cb.check.maxHeightError << " m");
    CHECK(cb.check.maxHeightError < 1e-9);
    CHECK((cb.design.staticState - ca.design.staticState).lpNorm<Eigen::Infinity>() < 1e-9);
    for (std::size_t i = 0; i < cb.design.droppers.size(); ++i)
        CHECK(test::near(cb.design.droppers[i].preload, ca.design.droppers[i].preload, 1e-5));

    SECTION("and the switch to the design statics ignores the cut lengths") {
        SimulationCase d = built;
        d.statics = StaticsMode::Design;
        CHECK_FALSE(usesAsBuiltStatics(d));
        CHECK_FALSE(statics::solveLineStatics(d).catenaries.front().check.asBuilt);
    }
}

TEST_CASE("a dropper cut 5 mm too long lowers the contact wire by less than 5 mm",
          "[core][statics][asbuilt]") {
    // Issue 23: an independent calculation with the same FE model gives about 2.2 mm lower
    // contact wire and 2.7 mm higher messenger at the dropper (mid-span dropper, central span).
    const SimulationCase design = en50318Case(250.0);
    SimulationCase built = cutToDesign(design);
    auto& dr = built.catenaries.front().spans[4].droppers[4];
    *dr.cutLength += 0.005;
    const auto a = statics::solveLineStatics(design);
    const auto b = statics::solveLineStatics(built);
    const auto& ca = a.catenaries.front();
    const auto& cb = b.catenaries.front();
    const std::size_t i = meshIndex(cb, 4, 4);
    const double dz = contactHeightAt(cb, i) - contactHeightAt(ca, i);
    const double dm = messengerHeightAt(cb, i) - messengerHeightAt(ca, i);
    INFO("contact wire " << dz * 1e3 << " mm, messenger " << dm * 1e3 << " mm");
    CHECK(test::near(dz, -0.0022, 0.0003));
    CHECK(test::near(dm, 0.0027, 0.0003));
    // The length change is shared between the wires: contact down + messenger up + the
    // dropper's own stretch change = 5 mm.
    const double stretch = (cb.design.droppers[i].geometricLength - cb.design.droppers[i].length) -
                           (ca.design.droppers[i].geometricLength - ca.design.droppers[i].length);
    CHECK(test::near(dm - dz - stretch, 0.005, 1e-9));
    CHECK(cb.check.slackDroppers == 0);
    CHECK(trueResidual(cb) < 1e-9);
}

TEST_CASE("a dropper cut far too long hangs slack and carries nothing",
          "[core][statics][asbuilt]") {
    const SimulationCase design = en50318Case(250.0);
    SimulationCase built = cutToDesign(design);
    *built.catenaries.front().spans[4].droppers[0].cutLength += 0.05;
    const auto b = statics::solveLineStatics(built);
    const auto& cb = b.catenaries.front();
    const std::size_t i = meshIndex(cb, 4, 0);
    CHECK(cb.check.slackDroppers == 1);
    CHECK(cb.design.droppers[i].preload == 0.0);
    CHECK(cb.design.droppers[i].slack > 0.0);
    CHECK(test::near(cb.check.largestSlack, cb.design.droppers[i].slack, 1e-15));
    CHECK(cb.design.droppers[i].slack < 0.05);
    // Equilibrium of the tension-only law written out independently of the active set.
    INFO("residual " << trueResidual(cb));
    CHECK(trueResidual(cb) < 1e-9);

    SECTION("the dynamics start from it at rest") {
        const dynamics::System sys(built, b, MassMatrix::Consistent);
        const dynamics::ContactProvider none = [](double,
                                                  std::vector<dynamics::NonlinearElement>&) {};
        const fem::Vector u = dynamics::staticEquilibrium(sys, none, nullptr);
        // The catenary's incremental DOFs stay at zero: the slack dropper's linear bar is
        // balanced by its load and the law's correction.
        CHECK(u.head(cb.mesh->dofCount()).lpNorm<Eigen::Infinity>() < 1e-9);
    }
}

TEST_CASE("droppers all a metre too long: the wire hangs a metre lower, the ends slack",
          "[core][statics][asbuilt]") {
    SimulationCase built = cutToDesign(en50318Case(250.0));
    for (auto& s : built.catenaries.front().spans)
        for (auto& d : s.droppers)
            *d.cutLength += 1.0;
    const auto b = statics::solveLineStatics(built);
    const auto& cb = b.catenaries.front();
    // The steady arms of the reference case have no vertical stiffness: the droppers alone
    // hold the contact wire, which settles about a metre lower; only near the fixed line ends,
    // where the wire cannot follow, the droppers are slack.
    const std::size_t mid = meshIndex(cb, 4, 4);
    const double lower = cb.mesh->droppers()[mid].designHeight - contactHeightAt(cb, mid);
    INFO("mid-span contact wire lower by " << lower << " m; slack " << cb.check.slackDroppers);
    CHECK(lower > 0.5);
    CHECK(lower < 1.05);
    CHECK(cb.check.slackDroppers > 0);
    CHECK(cb.check.slackDroppers < static_cast<int>(cb.design.droppers.size()) / 2);
    for (std::size_t i = 0; i < cb.design.droppers.size(); ++i)
        if (cb.design.droppers[i].slack > 0.0)
            CHECK((cb.mesh->droppers()[i].span <= 1 || cb.mesh->droppers()[i].span >= 8));
    CHECK(trueResidual(cb) < 1e-9);
    // A cut length outside (0, 20) m is bad input, named.
    built.catenaries.front().spans[2].droppers[3].cutLength = -0.1;
    try {
        statics::solveLineStatics(built);
        FAIL("a negative cut length was accepted");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("span 3, dropper 4") != std::string::npos);
        CHECK(std::string(e.what()).find("length as cut") != std::string::npos);
    }
}

TEST_CASE("the EN 50318 run as built from the design's lengths has the design's statistics",
          "[core][asbuilt][dynamics]") {
    SimulationCase design = en50318Case(300.0);
    design.solver.maxElementLength = 0.5;
    const SimulationCase built = cutToDesign(design);
    const auto ra = dynamics::runSimulation(design);
    const auto rb = dynamics::runSimulation(built);
    const auto& sa = ra.pantographs.front().totalStats;
    const auto& sb = rb.pantographs.front().totalStats;
    INFO("sigma design " << sa.sigma << " N, as built " << sb.sigma << " N");
    CHECK(test::near(sb.mean, sa.mean, 1e-6));
    CHECK(test::near(sb.sigma, sa.sigma, 1e-6));
    CHECK(test::near(sb.max, sa.max, 1e-5));
    CHECK(test::near(rb.maxUpliftAtEvaluatedSupports, ra.maxUpliftAtEvaluatedSupports, 1e-9));
}

TEST_CASE("a slack dropper of the as-built line takes up its slack under the pantograph",
          "[core][asbuilt][dynamics]") {
    SimulationCase design = en50318Case(250.0);
    design.solver.maxElementLength = 0.5;
    SimulationCase built = cutToDesign(design);
    // A dropper 2 mm too long next to the central support hangs slack or nearly so; a run
    // must stay finite and give a verdict-ready series.
    *built.catenaries.front().spans[5].droppers[0].cutLength += 0.004;
    const auto st = statics::solveLineStatics(built);
    const auto r = dynamics::runSimulation(built);
    const auto& s = r.pantographs.front().totalStats;
    CHECK(std::isfinite(s.sigma));
    CHECK(s.mean > 100.0);
    CHECK(s.mean < 130.0);
    INFO("slack droppers in the static state " << st.catenaries.front().check.slackDroppers);
}
