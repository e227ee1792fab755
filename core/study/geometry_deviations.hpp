// Realizes the random deviations of one Monte Carlo sample on a case: what the built line
// differs from its drawing by (docs/study-format.md, "Deviations").
//
// As built (Realization::AsBuilt, the default; issue 23): the droppers are cut to the drawing's
// schedule and hung by the as-built statics (core/statics/as_built_statics.hpp):
//   drawing   h_d = h_design(d) + z(x_d)              (the irregularity, as below)
//   cut       L_d = L(drawing, d) + ε_d                (the design statics' length, plus its error)
//   supports  each support's contact and messenger point moved by δ
// and the sample's designed heights (the drawing) also take the supports' line (1 − ξ) δ_a + ξ δ_b,
// so that the as-built statics read the support data from where the supports stand. A dropper cut
// too long for where it hangs is slack (counted by the statics), never refused; a dropper cut ε
// too long lowers the wire there by only part of ε, the messenger taking the rest.
//
// Designed heights (Realization::DesignedHeights, the realization before issue 23, kept to
// compare): every dropper of the deviated case gets its own designed contact-wire height
// (Dropper::contactHeight), computed from the base case's design and then changed:
//   h_d = h_design(d) − ε_d + (1 − ξ) δ_a + ξ δ_b + z(x_d)
// ε_d  dropper length error (Gaussian): a dropper cut ε too long holds the wire ε lower. It is
//      realized on the designed height, not on the unstretched length, because the statics
//      computes each dropper's length from the height it must hold; changing the height by −ε
//      makes the computed length longer by ε (exactly so when the messenger stays where it
//      is; to first order otherwise), and the deviated line stays an ordinary case file that
//      `run` can repeat, with one statics and one validation.
// δ    support height error (Gaussian) of the span's two supports a, b, ξ = x / length: the
//      support's contact-wire and messenger points move by δ, and the droppers, cut for the
//      drawing, carry the wire with the messenger line between the two supports.
// z    vertical irregularity from the PSD at the dropper's position along the track (one
//      profile per catenary); between the droppers the wire hangs as the statics says.
// η    dropper position error (Gaussian) moves the dropper along the span; it keeps the height
//      it was cut for (that of its designed position).
// With every σ and amplitude zero the deviated case holds, bit for bit, the design's own
// heights, so it runs exactly as the base case.
#pragma once

#include <cstdint>

#include "model/simulation_case.hpp"
#include "study/study_definition.hpp"

namespace catenaria::study {

// What one sample changed, for the run's record (root mean squares over the line, m).
struct RealizedDeviations {
    double dropperHeightRms = 0.0;    // of the change of the designed heights (as built: z + δ)
    double dropperPositionRms = 0.0;  // of η
    double supportHeightRms = 0.0;    // of δ
    double irregularityRms = 0.0;     // of z at the droppers
    double dropperLengthRms = 0.0;    // of ε (as built: on the cut lengths)
    int droppers = 0;
};

// The base case with the deviations of sample `sample` of a study seeded `seed`. Throws
// InputError (one sentence) when a position error moves a dropper out of its span or past a
// neighbour.
SimulationCase applyDeviations(const SimulationCase& base, const DeviationModel& model,
                               std::uint64_t seed, int sample,
                               RealizedDeviations* realized = nullptr);

}  // namespace catenaria::study
