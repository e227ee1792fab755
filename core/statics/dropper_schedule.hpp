// The dropper schedule (issue 23): what the installers cut, one row per dropper of every
// catenary in order along the line, stitch droppers included (named by their support), from the
// statics the case is hung by (design or as built). SI units.
#pragma once

#include <vector>

#include "model/simulation_case.hpp"
#include "statics/line_statics.hpp"

namespace catenaria::statics {

struct ScheduleRow {
    int catenary = 0;          // 0-based
    int span = 0;              // 0-based span the dropper lies in
    int dropper = 0;           // 0-based index in its span, or in its stitch wire
    int stitchSupport = -1;    // 0-based support of its stitch wire; −1: hangs from the messenger
    std::string type;          // dropper type name
    double trackPosition = 0;  // m along the track
    double fromSpanStart = 0;  // m from the span's start support
    double fromSupport = 0;    // m from the nearest support (a stitch dropper: from its own)
    double unstretchedLength = 0;  // m, as cut (the design's computed length, or the cut length)
    double clampToClamp = 0;       // m, messenger (or stitch wire) − contact-wire height, static
    double designedHeight = 0;     // m, the drawing's contact-wire height at the dropper
    double staticHeight = 0;       // m, the contact-wire height the statics hang it at
    double staticForce = 0;        // N, static dropper tension (0 when slack)
    double slack = 0;              // m, as built: unstretched − clamp-to-clamp of a slack dropper
    bool cutLengthGiven = false;   // the case gives this dropper's cut length
};

// `statics` must be solveLineStatics(c).
std::vector<ScheduleRow> dropperSchedule(const SimulationCase& c, const LineStatics& statics);

}  // namespace catenaria::statics
