// Each invalid field of a case gives its own message, naming where it is.
#include <algorithm>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "model/reference_cases.hpp"
#include "model/validation.hpp"
#include "statics/line_statics.hpp"

using namespace catenaria;

namespace {

std::string firstProblem(const SimulationCase& c) {
    const auto p = validateCase(c);
    return p.empty() ? std::string() : p.front();
}

}  // namespace

TEST_CASE("the reference case is valid", "[core][validation]") {
    CHECK(validateCase(en50318Case(250.0)).empty());
    CHECK(validateCase(en50318Case(300.0)).empty());
}

TEST_CASE("each invalid field has its own message", "[core][validation]") {
    SimulationCase c = en50318Case(250.0);
    SECTION("negative tension") {
        c.catenaries[0].contactWire.tension = -5.0;
        CHECK(firstProblem(c) ==
              "catenary 1, contact wire: tension must be positive and below 1e+06 N (got -5 N).");
    }
    SECTION("dropper outside its span") {
        c.catenaries[0].spans[2].droppers[8].position = 61.0;
        CHECK(firstProblem(c) ==
              "catenary 1, span 3, dropper 9: position 61 m is beyond the span length 60 m.");
    }
    SECTION("two droppers at one point") {
        c.catenaries[0].spans[3].droppers[1].position = 5.0;
        CHECK(firstProblem(c) ==
              "catenary 1, span 4, dropper 2: position 5 m must lie beyond the previous "
              "dropper's 5 m (droppers in order along the span, at distinct points).");
    }
    SECTION("droppers out of order") {
        c.catenaries[0].spans[5].droppers[2].position = 10.0;
        CHECK(firstProblem(c) ==
              "catenary 1, span 6, dropper 3: position 10 m must lie beyond the previous "
              "dropper's 10.5 m (droppers in order along the span, at distinct points).");
    }
    SECTION("designed height at a dropper not positive") {
        c.catenaries[0].spans[5].droppers[2].contactHeight = -5.3;
        CHECK(firstProblem(c) ==
              "catenary 1, span 6, dropper 3: designed contact-wire height "
              "must be within (0, 20) m (got -5.3 m).");
    }
    SECTION("pre-sag at a dropper not sane") {
        c.catenaries[0].spans[5].droppers[2].presag = 1.5;
        CHECK(firstProblem(c) ==
              "catenary 1, span 6, dropper 3: pre-sag must be smaller than "
              "1000 mm in size (got 1500 mm).");
        Span& shortSpan = c.catenaries[0].spans[5];
        shortSpan.droppers[2].presag = 0.055;
        CHECK(validateCase(c).empty());
    }
    SECTION("zero-length span") {
        c.catenaries[0].spans[6].length = 0.0;
        CHECK(firstProblem(c) == "catenary 1, span 7: length must be within (0, 200) m (got 0 m).");
    }
    SECTION("messenger support without stiffness") {
        c.catenaries[0].spans[1].start.messengerSupport.stiffness = 0.0;
        CHECK(firstProblem(c) ==
              "catenary 1, span 2 start support: messenger support must be "
              "fixed or have a positive stiffness (got 0 N/m).");
    }
    SECTION("pantograph spring count") {
        c.train[0].type.stiffness = {4200.0};
        CHECK(firstProblem(c) ==
              "pantograph 1: needs one stiffness per mass (got 1 for 2 masses).");
    }
    SECTION("no speed") {
        c.operation.speed = 0.0;
        CHECK(firstProblem(c) == "operation: speed must be within (0, 600] km/h (got 0 km/h).");
    }
    SECTION("pantograph off the line") {
        c.operation.endX = 700.0;
        CHECK(firstProblem(c) ==
              "operation: the leading pantograph must start on the line and "
              "the last one end on it (0 to 600 m).");
    }
    SECTION("zero element length") {
        c.solver.maxElementLength = 0.0;
        CHECK(firstProblem(c) ==
              "solver: maximum element length must be within (0, 5] m (got 0 m).");
    }
}

TEST_CASE("a design that needs a compressive dropper is refused, naming the dropper",
          "[core][validation][statics]") {
    SimulationCase c = en50318Case(250.0);
    // A pre-sag of −0.9 m (contact wire 0.9 m higher at mid-span) needs 8·0.9·T/L² = 40 N/m
    // upward, three times the wire's weight: droppers would have to push.
    c.catenaries[0].spans[4].presag = -0.9;
    c.catenaries[0].spans[4].start.encumbrance = 4.0;
    c.catenaries[0].spans[5].start.encumbrance = 4.0;
    try {
        statics::solveLineStatics(c);
        FAIL("no error");
    } catch (const InputError& e) {
        const std::string m = e.what();
        INFO(m);
        // The arched span pushes its neighbours' end droppers into compression too.
        CHECK(m.rfind("catenary 1, span ", 0) == 0);
        CHECK(m.find(", dropper ") != std::string::npos);
        CHECK(m.find("compressive dropper force") != std::string::npos);
    }
}

TEST_CASE("every bundled and seeded case is valid", "[core][validation]") {
    std::vector<SimulationCase> cases{en50318Case(250.0), en50318Case(300.0), overlapDemoCase(),
                                      en50318ShortLine(250.0)};
    for (int t = 1; t <= 6; ++t)
        for (int p = 1; p <= 4; ++p)
            try {
                cases.push_back(indicaCase(t, p));
            } catch (const std::exception&) {  // not every test has every train
            }
    for (const auto& c : cases) {
        INFO(c.name << ": " << firstProblem(c));
        CHECK(validateCase(c).empty());
    }
}

TEST_CASE("physically meaningless input is refused naming the field and the limit",
          "[core][validation]") {
    SimulationCase c = en50318Case(250.0);
    SECTION("contact wire at 0 m and at -5.3 m") {
        c.catenaries[0].spans[1].start.contactHeight = 0.0;
        CHECK(firstProblem(c) ==
              "catenary 1, span 2 start support: contact-wire height must be "
              "within (0, 20) m (got 0 m).");
        c.catenaries[0].spans[1].start.contactHeight = 5.3;
        c.catenaries[0].lastSupport.contactHeight = -5.3;
        CHECK(firstProblem(c) ==
              "catenary 1 last support: contact-wire height must be within "
              "(0, 20) m (got -5.3 m).");
    }
    SECTION("messenger tension not positive") {
        c.catenaries[0].messengerWire.tension = 0.0;
        CHECK(firstProblem(c) ==
              "catenary 1, messenger wire: tension must be positive and below "
              "1e+06 N (got 0 N).");
    }
    SECTION("2000 km/h") {
        c.operation.speed = kmhToMs(2000.0);
        CHECK(firstProblem(c) == "operation: speed must be within (0, 600] km/h (got 2000 km/h).");
    }
    SECTION("speed at or above the contact wire's wave speed sqrt(T/rho) = 438 km/h") {
        // √(20000 / 1.35) = 121.7 m/s = 438.2 km/h.
        c.operation.speed = std::sqrt(20000.0 / 1.35);
        CHECK(firstProblem(c) ==
              "operation: speed 438 km/h is at or above the wave speed √(T/ρ) = 438 km/h of the "
              "contact wire of catenary 1; raise its tension or lower the speed.");
        c.operation.speed = 0.999 * std::sqrt(20000.0 / 1.35);
        CHECK(validateCase(c).empty());
    }
    SECTION("an evaluation window the leading pantograph never reaches") {
        c.evaluation.windowStart = 590.0;
        c.evaluation.windowEnd = 600.0;
        CHECK(firstProblem(c) ==
              "evaluation: the leading pantograph never enters the window 590 "
              "to 600 m on its way from 10 to 590 m (operation start and end).");
        c.evaluation.windowStart = 500.0;  // partly: a warning
        c.evaluation.windowEnd = 620.0;
        CHECK(validateCase(c).empty());
        REQUIRE(caseWarnings(c).size() == 1);
        CHECK(caseWarnings(c)[0] ==
              "evaluation: the leading pantograph crosses only 500 to 590 m "
              "of the window 500 to 620 m; the statistics cover that part only: move the start or "
              "the end position so that it crosses the whole window.");
    }
    SECTION("an uplift point that is not a support") {
        c.evaluation.upliftSupports = {240.0, 270.0};
        CHECK(firstProblem(c) ==
              "evaluation, uplift point 2: 270 m is not at a support (the "
              "nearest is at 240 m; within 10 mm).");
        c.evaluation.upliftSupports = {240.004};  // within the tolerance
        CHECK(validateCase(c).empty());
    }
    SECTION("negative EA") {
        c.catenaries[0].contactWire.type.ea = -1.0e7;
        CHECK(firstProblem(c) ==
              "catenary 1, contact wire: axial stiffness EA must not be negative (got -1e+07 N).");
    }
    SECTION("a negative dropper EA beside a stiffness") {
        c.catenaries[0].spans[0].droppers[0].type.ea = -5.0;
        CHECK(firstProblem(c).rfind("catenary 1, span 1, dropper 1: dropper type", 0) == 0);
    }
    SECTION("huge values name the field, never a NaN") {
        c.catenaries[0].contactWire.tension = std::numeric_limits<double>::infinity();
        c.catenaries[0].spans[2].start.encumbrance = std::nan("");
        const auto p = validateCase(c);
        REQUIRE(p.size() >= 2);
        CHECK(p[0] ==
              "catenary 1, contact wire: tension must be positive and below 1e+06 N (got "
              "an infinite value N).");
        for (const auto& m : p) {
            INFO(m);
            CHECK(m.find("nan") == std::string::npos);
            CHECK(m.find("inf ") == std::string::npos);
        }
    }
    SECTION("a negative HHT-alpha beyond -1/3 and a NaN one") {
        c.solver.hhtAlpha = -0.5;
        CHECK(firstProblem(c) == "solver: HHT-α must be within [-1/3, 0] (got -0.5).");
        c.solver.hhtAlpha = std::nan("");
        CHECK(firstProblem(c) ==
              "solver: HHT-α must be within [-1/3, 0] (got a value that is "
              "not a number).");
    }
    SECTION("a Lagrange case needs no penalty stiffness") {
        c.solver.contact = ContactMethod::Lagrange;
        c.solver.contactStiffness = 0.0;
        CHECK(validateCase(c).empty());
    }
}

TEST_CASE("warnings are a channel of their own", "[core][validation]") {
    SimulationCase c = en50318Case(250.0);
    CHECK(caseWarnings(c).empty());
    SECTION("above 0.7 of the wave speed: a warning, not an error") {
        c.operation.speed = kmhToMs(320.0);  // 0.73 × 438 km/h
        CHECK(validateCase(c).empty());
        const auto w = caseWarnings(c);
        REQUIRE(w.size() == 1);
        CHECK(w[0] ==
              "operation: speed 320 km/h is above 70 % of the wave speed 438 km/h of the "
              "contact wire of catenary 1 (the usual design limit): expect large uplift "
              "and contact loss; lower the speed or raise the contact-wire tension.");
    }
    SECTION("a dropper with a height and a pre-sag") {
        c.catenaries[0].spans[5].droppers[2].contactHeight = 5.25;
        c.catenaries[0].spans[5].droppers[2].presag = 0.04;
        const auto w = caseWarnings(c);
        REQUIRE(w.size() == 1);
        CHECK(w[0] ==
              "catenary 1, span 6, dropper 3: both a designed height and a pre-sag are "
              "given; the height 5.25 m is used; clear one of the two in the dropper table.");
    }
    SECTION("a trailing pantograph that starts before the line says so and what to do") {
        c.train.push_back(c.train.front());
        c.train.back().offset = 200.0;  // starts at 10 − 200 = −190 m, crosses 240 to 360 m
        const auto w = caseWarnings(c);
        REQUIRE(w.size() == 1);
        CHECK(w[0] ==
              "operation: pantograph 2 starts at -190 m, 190 m before the line begins at 0 m, "
              "and runs without a contact wire until it reaches it; start the leading "
              "pantograph at 200 m or later.");
    }
    SECTION("a time step fitted to the run by a few steps in thousands is not a warning") {
        c.solver.timeStep = 0.0007;  // 8.352 s of 0.7 ms: 0.700025 ms used, 0.004 % off
        CHECK(caseWarnings(c).empty());
    }
    SECTION("a time step changed by more than 1 % to fit the run says so and what to do") {
        // 0.5 m at 250 km/h: 7.2 ms; 2 ms steps → 4 steps of 1.8 ms (10 % off).
        c.operation.endX = c.operation.startX + 0.5;
        c.evaluation.windowStart = c.operation.startX;
        c.evaluation.windowEnd = c.operation.endX;
        c.evaluation.upliftSupports.clear();
        c.solver.timeStep = 0.002;
        const auto w = caseWarnings(c);
        const auto it = std::find_if(w.begin(), w.end(), [](const std::string& m) {
            return m.rfind(
                       "solver: the run of 0.0072 s is not a whole number of 2 ms steps; the "
                       "step used is 1.8 ms (10 % off)",
                       0) == 0;
        });
        REQUIRE(it != w.end());
        CHECK(it->find("choose a step that divides the run, e.g. 1.8 ms.") != std::string::npos);
    }
    SECTION("a time step too coarse for the evaluated band and for the mesh") {
        // EN 50318 at 250 km/h (69.4 m/s), 0.25 m elements, 20 Hz: at most 2.5 ms for the band
        // (20 steps per 50 ms period) and 3.6 ms for the mesh; 0.5 ms is well inside both.
        c.solver.timeStep = 0.0025;  // exactly 20 steps per period, 0.17 m per step: no warning
        for (const auto& w : caseWarnings(c))
            CHECK(w.find("per period") == std::string::npos);
        c.solver.timeStep = 0.01;
        const auto w = caseWarnings(c);
        auto has = [&](const std::string& start) {
            return std::any_of(w.begin(), w.end(),
                               [&](const std::string& m) { return m.rfind(start, 0) == 0; });
        };
        CHECK(
            has("solver: the time step 10 ms gives fewer than 20 steps per period of the 20 Hz "
                "cut-off, so the evaluated band is integrated with errors of several per cent; "
                "use at most 2.5 ms."));
        CHECK(
            has("solver: the pantographs travel 0.694444 m per time step, more than the element "
                "length 0.25 m, so the contact runs past elements between steps; use at most "
                "3.6 ms."));
        c.solver.maxElementLength = 1.0;  // coarser mesh: only the band remains
        c.solver.timeStep = 0.004;
        const auto w2 = caseWarnings(c);
        CHECK(std::none_of(w2.begin(), w2.end(), [](const std::string& m) {
            return m.find("per time step") != std::string::npos;
        }));
    }
    CHECK(roundedTime(6.959999999998862) == 6.96);
}
