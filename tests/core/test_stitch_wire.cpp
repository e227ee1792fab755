// Stitch wires (core/model/stitch_wire.hpp): the stitch wire's static shape against the closed
// form of a tensioned beam pinned at its clamps; the designed contact-wire height held at every
// dropper including the stitch droppers; the elasticity non-uniformity of the same line with and
// without stitch wires; the validation messages.
#include <catch2/catch.hpp>
#include <cmath>

#include "fem/catenary_mesh.hpp"
#include "model/validation.hpp"
#include "statics/catenary_statics.hpp"
#include "statics/elasticity.hpp"

using namespace catenaria;

namespace {

DropperType dropper() {
    DropperType d;
    d.name = "BzII 10";
    d.ea = 1.1e6;  // N, 110 GPa × 10 mm²
    d.linearMass = 0.089;
    d.clampMassContact = 0.195;
    d.clampMassMessenger = 0.165;
    return d;
}

StitchWire stitchWire(double ei) {
    StitchWire s;
    s.type = {"BzII 35 stitch wire", 0.3115, 0.0, ei};
    s.tension = 2800.0;
    s.length = 18.0;
    s.droppers = {{-4.5, dropper()}, {4.5, dropper()}};
    return s;
}

// A System 25-like line (Bane NOR: AC-120 15 kN, Bz 70 15 kN, Bz 35 stitch 2.8 kN, system height
// 1.8 m): `spans` spans of 60 m. With `stitched`, every intermediate support has an 18 m stitch
// wire with droppers at ±4.5 m; without, droppers at the same points hang from the messenger.
Catenary line(int spans, bool stitched, double stitchEi = 1.5) {
    Catenary c;
    c.name = stitched ? "stitched" : "unstitched";
    c.contactWire = {{"AC-120", 1.067, 0.0, 137.5}, 15000.0};
    c.messengerWire = {{"Bz 70", 0.623, 0.0, 2.0}, 15000.0};
    Support plain;
    plain.contactHeight = 5.3;
    plain.encumbrance = 1.8;
    plain.messengerSupport.stiffness = 5e4;
    Support withStitch = plain;
    withStitch.stitchWire = stitchWire(stitchEi);
    for (int s = 0; s < spans; ++s) {
        Span span;
        span.length = 60.0;
        span.start = stitched && s > 0 ? withStitch : plain;
        std::vector<double> xs = {9.5, 17.75, 26.0, 34.0, 42.25, 50.5};
        if (!stitched || s == 0)
            xs.insert(xs.begin(), 4.5);
        if (!stitched || s == spans - 1)
            xs.push_back(55.5);
        for (double x : xs)
            span.droppers.push_back({x, dropper(), {}, {}});
        c.spans.push_back(span);
    }
    c.lastSupport = plain;
    return c;
}

// Deflection (downward) of a beam of bending stiffness ei under tension t, pinned at 0 and l:
// under a point load p at a, and under a uniform load q. k = √(t/ei).
double pointLoadDeflection(double x, double a, double p, double t, double ei, double l) {
    const double k = std::sqrt(t / ei);
    if (x > a)
        return pointLoadDeflection(l - x, l - a, p, t, ei, l);
    return p / t *
           (x * (l - a) / l - std::sinh(k * (l - a)) * std::sinh(k * x) / (k * std::sinh(k * l)));
}
double uniformLoadDeflection(double x, double q, double t, double ei, double l) {
    const double k = std::sqrt(t / ei);
    return q / t *
           (0.5 * x * (l - x) -
            (1.0 - std::cosh(k * (x - 0.5 * l)) / std::cosh(0.5 * k * l)) / (k * k));
}

}  // namespace

TEST_CASE("a stitch wire hangs as a tensioned beam pinned at its clamps (closed form)", "[core]") {
    // EI 50 N·m² so that the bending length √(EI/T) = 0.13 m is resolved by 0.05 m elements;
    // the closed form then holds to the discretisation error of the Hermite elements.
    const double ei = 50.0;
    const Catenary c = line(2, true, ei);
    const fem::CatenaryMesh mesh(c, 0.05);
    const fem::CatenaryDesign design = statics::designCatenary(mesh, "catenary 1");
    REQUIRE(mesh.stitchWires().size() == 1);
    const fem::MeshStitchWire& sw = mesh.stitchWires().front();
    const double x0 = mesh.x(sw.firstNode), l = mesh.x(sw.lastNode) - x0;
    REQUIRE(l == Approx(18.0).margin(1e-9));
    auto height = [&](int node) {
        return design.staticState[mesh.fullIndex(node, fem::Wire::Stitch, false)];
    };
    const double h0 = height(sw.firstNode), h1 = height(sw.lastNode);
    // The clamps are the messenger's points.
    CHECK(h0 == design.staticState[fem::fullIndex(sw.firstNode, fem::Wire::Messenger, false)]);
    // Loads on the stitch wire: its weight, and at each stitch dropper the preload plus the
    // upper clamp and half the dropper wire.
    struct Load {
        double a, p;
    };
    std::vector<Load> loads;
    const auto& drops = mesh.droppers();
    for (std::size_t i = 0; i < drops.size(); ++i)
        if (drops[i].stitchSupport == sw.support)
            loads.push_back(
                {drops[i].x - x0, design.droppers[i].preload + (drops[i].type.clampMassMessenger +
                                                                0.5 * design.droppers[i].mass) *
                                                                   kGravity});
    REQUIRE(loads.size() == 2);
    CHECK(loads[0].p > 50.0);  // the stitch droppers carry the contact wire
    double worst = 0.0, sag = 0.0;
    for (int n = sw.firstNode + 1; n < sw.lastNode; ++n) {
        const double x = mesh.x(n) - x0;
        double w = uniformLoadDeflection(x, c.support(1).stitchWire->type.linearMass * kGravity,
                                         2800.0, ei, l);
        for (const Load& ld : loads)
            w += pointLoadDeflection(x, ld.a, ld.p, 2800.0, ei, l);
        const double closed = h0 + (h1 - h0) * x / l - w;
        worst = std::max(worst, std::abs(height(n) - closed));
        sag = std::max(sag, w);
    }
    INFO("largest sag " << sag * 1e3 << " mm, largest difference " << worst * 1e3 << " mm");
    CHECK(sag > 0.1);  // the stitch wire sags ~ 0.2 m: the comparison is not trivial
    CHECK(worst < 1e-4);
}

TEST_CASE("stitch droppers hold the designed contact-wire height like the other droppers",
          "[core]") {
    const Catenary c = line(6, true);
    const fem::CatenaryMesh mesh(c, 0.25);
    const fem::CatenaryDesign design = statics::designCatenary(mesh, "catenary 1");
    const statics::StaticCheck check = statics::checkAssembledStatics(mesh, design);
    int stitchDroppers = 0;
    double worst = 0.0;
    for (const auto& d : mesh.droppers()) {
        const double h = check.solvedState[fem::fullIndex(d.node, fem::Wire::Contact, false)];
        worst = std::max(worst, std::abs(h - d.designHeight));
        if (d.stitchSupport >= 0)
            ++stitchDroppers;
    }
    CHECK(stitchDroppers == 2 * 5);  // two on each of the five intermediate supports
    CHECK(worst < 1e-3);
    CHECK(check.maxHeightError < 1e-3);
    for (std::size_t i = 0; i < mesh.droppers().size(); ++i) {
        CHECK(design.droppers[i].preload > 0.0);
        CHECK(design.droppers[i].length > 0.3);
    }
}

TEST_CASE("a stitch wire evens out the elasticity along the span", "[core]") {
    auto curve = [](bool stitched) {
        const Catenary c = line(6, stitched);
        const fem::CatenaryMesh mesh(c, 0.25);
        const fem::CatenaryDesign design = statics::designCatenary(mesh, "catenary 1");
        const fem::CatenaryMatrices m = fem::assembleCatenary(mesh, design);
        return statics::contactWireElasticity(mesh, m, 2, 0.25);  // span 3, between stitches
    };
    const statics::ElasticityCurve with = curve(true), without = curve(false);
    INFO("non-uniformity with stitch wire " << with.nonuniformity() * 100 << " %, without "
                                            << without.nonuniformity() * 100 << " %");
    INFO("at the support " << with.atSupport * 1e3 << " vs " << without.atSupport * 1e3
                           << " mm/N, mid-span " << with.atMidspan * 1e3 << " vs "
                           << without.atMidspan * 1e3 << " mm/N");
    CHECK(with.nonuniformity() < without.nonuniformity());
    CHECK(with.atSupport > without.atSupport);  // softer at the support
    CHECK(with.atMidspan == Approx(without.atMidspan).epsilon(0.1));
}

TEST_CASE("bad stitch wires are refused naming the support and the limit", "[core]") {
    Catenary c = line(3, true);
    c.spans[1].start.stitchWire->length = 130.0;
    c.spans[2].start.stitchWire->tension = 0.0;
    c.spans[2].start.stitchWire->droppers[1].position = 9.5;
    c.spans[0].start.stitchWire = stitchWire(1.5);
    const auto problems = validateCatenary(c, "catenary 1");
    auto has = [&](const std::string& text) {
        for (const auto& p : problems)
            if (p.find(text) != std::string::npos)
                return true;
        return false;
    };
    CHECK(has("catenary 1, support 1, stitch wire: a stitch wire needs a span on both sides"));
    CHECK(has("catenary 1, support 2, stitch wire: length 130 m puts a clamp beyond"));
    CHECK(has(
        "catenary 1, support 3, stitch wire: tension must be positive and below 1e+06 N (got 0 N"));
    CHECK(
        has("catenary 1, support 3, stitch dropper 2: position 9.5 m (from the support) must "
            "lie strictly between the clamps at ±9 m."));
    CHECK(validateCatenary(line(3, true), "catenary 1").empty());
}
