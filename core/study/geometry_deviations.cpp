#include "study/geometry_deviations.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fem/catenary_mesh.hpp"
#include "model/validation.hpp"
#include "statics/catenary_statics.hpp"
#include "study/irregularity.hpp"
#include "study/random_stream.hpp"

namespace catenaria::study {

namespace {

// As built: every dropper of `c` (whose designed heights are the drawing the droppers are cut
// for) gets the length the design statics compute for it, plus its length error; then the
// drawing takes the support line's shift too (the supports are built off by their errors, so
// the as-built statics take their data from there). Stitch droppers are cut to the drawing.
void cutToDrawing(SimulationCase& c, const std::vector<std::vector<std::vector<double>>>& error,
                  const std::vector<std::vector<std::vector<double>>>& shift,
                  double maxElementLength) {
    for (std::size_t ci = 0; ci < c.catenaries.size(); ++ci) {
        Catenary& cat = c.catenaries[ci];
        const fem::CatenaryMesh mesh(cat, maxElementLength);
        const fem::CatenaryDesign drawing = statics::designCatenary(
            mesh, "catenary " + std::to_string(ci + 1), statics::DesignRule::AllowCompression);
        for (std::size_t i = 0; i < mesh.droppers().size(); ++i) {
            const fem::MeshDropper& d = mesh.droppers()[i];
            const double length = drawing.droppers[i].length;
            if (d.stitchSupport >= 0) {
                Support& sup = static_cast<std::size_t>(d.stitchSupport) < cat.spans.size()
                                   ? cat.spans[static_cast<std::size_t>(d.stitchSupport)].start
                                   : cat.lastSupport;
                sup.stitchWire->droppers[static_cast<std::size_t>(d.index)].cutLength = length;
                continue;
            }
            const auto s = static_cast<std::size_t>(d.span), k = static_cast<std::size_t>(d.index);
            Dropper& dr = cat.spans[s].droppers[k];
            dr.cutLength = length + error[ci][s][k];
            *dr.contactHeight += shift[ci][s][k];
        }
    }
}

}  // namespace

SimulationCase applyDeviations(const SimulationCase& base, const DeviationModel& m,
                               std::uint64_t seed, int sample, RealizedDeviations* realized) {
    SimulationCase out = base;
    RandomStream lengthRandom(seed, sample, DeviationKind::DropperLength);
    RandomStream positionRandom(seed, sample, DeviationKind::DropperPosition);
    RandomStream supportRandom(seed, sample, DeviationKind::SupportHeight);
    RandomStream profileRandom(seed, sample, DeviationKind::Irregularity);
    RealizedDeviations rd;
    double sumH = 0.0, sumX = 0.0, sumS = 0.0, sumZ = 0.0, sumE = 0.0;
    int supports = 0;
    const bool asBuilt = m.realization == Realization::AsBuilt && m.changesHeights();
    // Per catenary, span and dropper (as built): the length error and the support line's shift.
    std::vector<std::vector<std::vector<double>>> lengthError(out.catenaries.size()),
        shift(out.catenaries.size());
    std::vector<std::vector<double>> supportDelta(out.catenaries.size());
    for (std::size_t ci = 0; ci < out.catenaries.size(); ++ci) {
        lengthError[ci].resize(base.catenaries[ci].spans.size());
        shift[ci].resize(base.catenaries[ci].spans.size());
        const Catenary& design = base.catenaries[ci];
        Catenary& cat = out.catenaries[ci];
        // Support height errors, one per support in order along the line.
        std::vector<double> delta(design.spans.size() + 1, 0.0);
        if (m.supportHeightSigma)
            for (double& d : delta) {
                d = *m.supportHeightSigma * supportRandom.gaussian();
                sumS += d * d;
                ++supports;
            }
        std::vector<CosineComponent> profile;
        if (m.irregularity)
            profile = realizeIrregularity(*m.irregularity, profileRandom);
        const auto sx = design.supportPositions();
        for (std::size_t s = 0; s < design.spans.size(); ++s) {
            const Span& span = design.spans[s];
            Span& outSpan = cat.spans[s];
            for (std::size_t d = 0; d < span.droppers.size(); ++d) {
                Dropper& dr = outSpan.droppers[d];
                const double eps =
                    m.dropperLengthSigma ? *m.dropperLengthSigma * lengthRandom.gaussian() : 0.0;
                const double eta = m.dropperPositionSigma
                                       ? *m.dropperPositionSigma * positionRandom.gaussian()
                                       : 0.0;
                if (!m.changesHeights() && !m.dropperPositionSigma)
                    continue;
                const double xi = span.droppers[d].position / span.length;
                dr.position = span.droppers[d].position + eta;
                const double z =
                    profile.empty() ? 0.0 : irregularityAt(profile, sx[s] + dr.position);
                const double supportShift = (1.0 - xi) * delta[s] + xi * delta[s + 1];
                const double h = fem::designedDropperHeight(design, s, d);
                double change = supportShift + z;
                if (asBuilt) {
                    // The drawing the droppers are cut for: the irregularity only (the supports'
                    // errors are in the built supports, the length error in the cut).
                    dr.contactHeight = h + z;
                    lengthError[ci][s].push_back(eps);
                    shift[ci][s].push_back(supportShift);
                } else {
                    change -= eps;
                    dr.contactHeight = h + change;
                }
                dr.presag.reset();
                sumH += change * change;
                sumX += eta * eta;
                sumZ += z * z;
                sumE += eps * eps;
                ++rd.droppers;
            }
            // Position errors keep every dropper strictly inside its span and in order.
            double prev = 0.0;
            for (std::size_t d = 0; d < outSpan.droppers.size(); ++d) {
                const double x = outSpan.droppers[d].position;
                if (!(x > prev) || !(x < span.length)) {
                    char b[320];
                    std::snprintf(b, sizeof b,
                                  "deviations: in sample %d the dropper-position error moves "
                                  "dropper %zu of span %zu of catenary %zu to %.3f m, outside "
                                  "its span or past its neighbour; give a smaller "
                                  "\"dropper_position_sigma_m\".",
                                  sample + 1, d + 1, s + 1, ci + 1, x);
                    throw InputError(b);
                }
                prev = x;
            }
        }
        supportDelta[ci] = delta;
    }
    if (asBuilt)
        cutToDrawing(out, lengthError, shift, base.solver.maxElementLength);
    for (std::size_t ci = 0; ci < out.catenaries.size(); ++ci) {
        Catenary& cat = out.catenaries[ci];
        for (std::size_t i = 0; i <= cat.spans.size(); ++i) {
            Support& sup = i < cat.spans.size() ? cat.spans[i].start : cat.lastSupport;
            sup.contactHeight += supportDelta[ci][i];
        }
    }
    if (asBuilt)
        out.statics = StaticsMode::AsBuilt;
    if (rd.droppers > 0) {
        rd.dropperHeightRms = std::sqrt(sumH / rd.droppers);
        rd.dropperPositionRms = std::sqrt(sumX / rd.droppers);
        rd.irregularityRms = std::sqrt(sumZ / rd.droppers);
        rd.dropperLengthRms = std::sqrt(sumE / rd.droppers);
    }
    if (supports > 0)
        rd.supportHeightRms = std::sqrt(sumS / supports);
    if (realized)
        *realized = rd;
    return out;
}

}  // namespace catenaria::study
