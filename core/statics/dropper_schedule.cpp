#include "statics/dropper_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace catenaria::statics {

std::vector<ScheduleRow> dropperSchedule(const SimulationCase& c, const LineStatics& statics) {
    std::vector<ScheduleRow> rows;
    for (std::size_t ci = 0; ci < statics.catenaries.size(); ++ci) {
        const CatenaryStatics& cs = statics.catenaries[ci];
        const Catenary& cat = c.catenaries[ci];
        const std::vector<double> sx = cat.supportPositions();
        const auto& drops = cs.mesh->droppers();
        for (std::size_t i = 0; i < drops.size(); ++i) {
            const fem::MeshDropper& d = drops[i];
            const fem::DropperDesign& dd = cs.design.droppers[i];
            ScheduleRow r;
            r.catenary = static_cast<int>(ci);
            r.span = d.span;
            r.dropper = d.index;
            r.stitchSupport = d.stitchSupport;
            r.type = d.type.name;
            r.trackPosition = d.x;
            r.fromSpanStart = d.x - sx[static_cast<std::size_t>(d.span)];
            if (d.stitchSupport >= 0)
                r.fromSupport = d.x - sx[static_cast<std::size_t>(d.stitchSupport)];
            else
                r.fromSupport =
                    std::min(r.fromSpanStart, sx[static_cast<std::size_t>(d.span) + 1] - d.x);
            r.unstretchedLength = dd.length;
            r.clampToClamp = dd.geometricLength;
            r.designedHeight = d.designHeight;
            r.staticHeight =
                cs.design.staticState[fem::fullIndex(d.node, fem::Wire::Contact, false)];
            r.staticForce = dd.preload;
            r.slack = dd.slack;
            r.cutLengthGiven = d.cutLength.has_value();
            rows.push_back(r);
        }
    }
    return rows;
}

}  // namespace catenaria::statics
