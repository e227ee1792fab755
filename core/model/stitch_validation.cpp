#include "model/stitch_validation.hpp"

#include <cmath>
#include <sstream>

namespace catenaria {
namespace {

// A number for a message, never "nan" or "inf".
std::string num(double v) {
    if (std::isnan(v))
        return "a value that is not a number";
    if (std::isinf(v))
        return v > 0 ? "an infinite value" : "a negative infinite value";
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

void validateStitchWires(const Catenary& c, const std::string& where,
                         std::vector<std::string>& out) {
    const std::size_t n = c.spans.size();
    for (std::size_t i = 0; i <= n; ++i) {
        const auto& sw = c.support(i).stitchWire;
        if (!sw)
            continue;
        const std::string w = where + ", support " + std::to_string(i + 1) + ", stitch wire";
        if (i == 0 || i == n) {
            out.push_back(w +
                          ": a stitch wire needs a span on both sides of its support (not at "
                          "the first or last support).");
            continue;
        }
        if (!std::isfinite(sw->tension) || sw->tension <= 0.0 || sw->tension >= 1.0e6)
            out.push_back(w + ": tension must be positive and below 1e+06 N (got " +
                          num(sw->tension) + " N; typically 2–4 kN).");
        if (!(sw->type.linearMass > 0.0) || sw->type.ei < 0.0)
            out.push_back(w + ": the wire type needs a positive linear mass and EI ≥ 0.");
        const double half = 0.5 * sw->length;
        const double before = c.spans[i - 1].length, after = c.spans[i].length;
        if (!std::isfinite(sw->length) || sw->length <= 0.0) {
            out.push_back(w + ": length must be positive (got " + num(sw->length) +
                          " m; typically 14–20 m).");
            continue;
        }
        if (half >= before || half >= after)
            out.push_back(w + ": length " + num(sw->length) +
                          " m puts a clamp beyond the neighbouring support (half of it must be "
                          "shorter than both spans, " +
                          num(before) + " and " + num(after) + " m).");
        const double prevHalf =
            i >= 2 && c.support(i - 1).stitchWire ? 0.5 * c.support(i - 1).stitchWire->length : 0;
        if (prevHalf > 0.0 && prevHalf + half >= before)
            out.push_back(w + ": it overlaps the stitch wire of support " + std::to_string(i) +
                          " (their half lengths add up to " + num(prevHalf + half) +
                          " m, the span is " + num(before) + " m).");
        if (sw->droppers.empty())
            out.push_back(w + ": it carries no stitch droppers.");
        double prev = -half;
        for (std::size_t d = 0; d < sw->droppers.size(); ++d) {
            const auto& sd = sw->droppers[d];
            const std::string dw = where + ", support " + std::to_string(i + 1) +
                                   ", stitch dropper " + std::to_string(d + 1);
            if (sd.cutLength &&
                (!std::isfinite(*sd.cutLength) || *sd.cutLength <= 0.0 || *sd.cutLength >= 20.0))
                out.push_back(dw + ": the length as cut must be within (0, 20) m (got " +
                              num(*sd.cutLength) + " m).");
            if (!std::isfinite(sd.position) || std::abs(sd.position) >= half)
                out.push_back(dw + ": position " + num(sd.position) +
                              " m (from the support) must lie strictly between the clamps at ±" +
                              num(half) + " m.");
            else if (std::abs(sd.position) < 1e-6)
                out.push_back(dw +
                              ": a stitch dropper at the support itself is not supported "
                              "(give it a position before or after the support).");
            else if (sd.position <= prev + 1e-6 && d > 0)
                out.push_back(dw + ": position " + num(sd.position) +
                              " m must lie beyond the previous stitch dropper's " + num(prev) +
                              " m.");
            if (std::isfinite(sd.position))
                prev = sd.position;
            if (!(sd.type.stiffness > 0.0) && !(sd.type.ea > 0.0))
                out.push_back(dw + ": dropper stiffness (or EA) must be positive.");
            if (sd.type.linearMass < 0.0 || sd.type.clampMassContact < 0.0 ||
                sd.type.clampMassMessenger < 0.0)
                out.push_back(dw + ": dropper and clamp masses must not be negative.");
            // A stitch dropper on the point of a span dropper would put two droppers on one
            // contact-wire point.
            const bool afterSupport = sd.position > 0.0;
            const Span& span = c.spans[afterSupport ? i : i - 1];
            const double local = afterSupport ? sd.position : span.length + sd.position;
            for (std::size_t k = 0; k < span.droppers.size(); ++k)
                if (std::abs(span.droppers[k].position - local) < 1e-6)
                    out.push_back(dw + ": it falls on dropper " + std::to_string(k + 1) +
                                  " of span " + std::to_string(afterSupport ? i + 1 : i) + " (at " +
                                  num(local) + " m); move one of them.");
        }
    }
}

}  // namespace catenaria
