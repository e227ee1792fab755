// The EN 50318:2002 reference catenary: dropper lengths, heights and elasticity against the
// code-to-code values of shared/reference/en50318-2002.md.
#include <catch2/catch.hpp>

#include "model/reference_cases.hpp"
#include "statics/line_statics.hpp"
#include "support/approx.hpp"

using namespace catenaria;

TEST_CASE("EN 50318 reference catenary statics match the code-to-code values", "[core][statics]") {
    const SimulationCase c = en50318Case(250.0);
    const auto st = statics::solveLineStatics(c);
    const auto& cs = st.catenaries.front();

    SECTION("the assembled model reproduces the designed heights") {
        INFO("max height error " << cs.check.maxHeightError << " m");
        CHECK(cs.check.maxHeightError < 1e-3);
        CHECK(cs.check.maxStateError < 1e-6);
    }
    SECTION("dropper lengths of a central span within 2 mm") {
        const double expected[9] = {0.984, 0.797, 0.636, 0.539, 0.507, 0.539, 0.636, 0.797, 0.984};
        int checked = 0;
        double shortest = 1e9, longest = 0.0;
        for (std::size_t i = 0; i < cs.design.droppers.size(); ++i) {
            const auto& d = cs.mesh->droppers()[i];
            shortest = std::min(shortest, cs.design.droppers[i].length);
            longest = std::max(longest, cs.design.droppers[i].length);
            if (d.span != 4)
                continue;
            INFO("dropper " << d.index + 1 << ": " << cs.design.droppers[i].length << " m");
            CHECK(test::near(cs.design.droppers[i].length, expected[d.index], 2e-3));
            ++checked;
        }
        CHECK(checked == 9);
        // Whole line 0.507–0.989 m.
        CHECK(test::near(shortest, 0.507, 2e-3));
        CHECK(test::near(longest, 0.989, 2e-3));
    }
    SECTION("dropper preloads of a central span 81.6–105.3 N") {
        double lo = 1e9, hi = 0.0;
        for (std::size_t i = 0; i < cs.design.droppers.size(); ++i)
            if (cs.mesh->droppers()[i].span == 4) {
                lo = std::min(lo, cs.design.droppers[i].preload);
                hi = std::max(hi, cs.design.droppers[i].preload);
            }
        INFO("preloads " << lo << " – " << hi << " N");
        CHECK(test::near(lo, 81.6, 0.0, 0.02));
        CHECK(test::near(hi, 105.3, 0.0, 0.02));
    }
    SECTION("elasticity of span 5 within 3 %") {
        const auto el = statics::contactWireElasticity(*cs.mesh, cs.matrices, 4);
        INFO("support " << el.atSupport * 1e3 << ", mid " << el.atMidspan * 1e3 << ", max "
                        << el.max * 1e3 << ", min " << el.min * 1e3 << " mm/N");
        CHECK(test::near(el.atSupport * 1e3, 0.267, 0.0, 0.03));
        CHECK(test::near(el.atMidspan * 1e3, 0.467, 0.0, 0.03));
        CHECK(test::near(el.max * 1e3, 0.496, 0.0, 0.03));
        CHECK(test::near(el.min * 1e3, 0.210, 0.0, 0.03));
        CHECK(test::near(el.nonuniformity() * 100.0, 40.5, 2.0));
    }
}

TEST_CASE("elasticity under a large force: droppers slacken, the wire is softer",
          "[core][statics]") {
    const SimulationCase c = en50318Case(250.0);
    const auto st = statics::solveLineStatics(c);
    const auto& cs = st.catenaries.front();
    const auto small = statics::contactWireElasticity(*cs.mesh, cs.matrices, 4);
    // 1 N slackens nothing (preloads are 80–105 N): the same as the linear value.
    const auto one =
        statics::contactWireElasticity(*cs.mesh, cs.matrices, 4, 0.25, 1.0, &cs.design);
    CHECK(test::near(one.atMidspan, small.atMidspan, 1e-15, 1e-10));
    // 1000 N lifts the wire far above the droppers' stretch: softer everywhere it slackens.
    const auto big =
        statics::contactWireElasticity(*cs.mesh, cs.matrices, 4, 0.25, 1000.0, &cs.design);
    INFO("1000 N: mid " << big.atMidspan * 1e3 << ", support " << big.atSupport * 1e3 << " mm/N");
    CHECK(big.atMidspan > 1.05 * small.atMidspan);
    CHECK(big.atSupport > 1.05 * small.atSupport);
    for (std::size_t i = 0; i < big.x.size(); ++i)
        CHECK(big.elasticity[i] >= small.elasticity[i] - 1e-12);
}
