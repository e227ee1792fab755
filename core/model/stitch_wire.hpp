// Stitch wire at a support (issue 17): a short prestressed wire clamped to the messenger on both
// sides of the support, from which stitch droppers hold the contact wire near the support, so
// that the elasticity there comes closer to mid-span. SI units.
//
// Model (2-D, like the main wires): a tensioned Hermite beam between its two clamps; each clamp
// ties the stitch wire's vertical displacement to the messenger's (a pin: the slopes are free),
// the stitch wire is not held at the support itself. Its stitch droppers are tension-only bars
// between the stitch wire and the contact wire, designed like the other droppers (the contact
// wire held at its designed height there; unstretched length from the static shape).
#pragma once

#include <optional>
#include <vector>

#include "model/components.hpp"

namespace catenaria {

// A dropper hanging from a stitch wire.
struct StitchDropper {
    double position = 0.0;  // m from the support along the track (negative = before it)
    DropperType type;
    std::optional<double> cutLength{};  // m, unstretched length as cut (as built)
};

struct StitchWire {
    WireType type;
    double tension = 0.0;                 // N
    double length = 0.0;                  // m; clamped to the messenger at support ∓ length / 2
    std::vector<StitchDropper> droppers;  // ascending position, strictly inside ±length/2
};

}  // namespace catenaria
