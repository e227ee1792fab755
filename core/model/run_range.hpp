// The run range of a new case fitted to its own line (issue 22, item 6): the evaluation window
// is the middle third of the line (ends on the nearest supports), the uplift is measured at the
// supports inside the window, and the leading pantograph runs far enough for every pantograph
// of the train to cross the whole window (the trailing one starts on the line when the line is
// long enough; caseWarnings says so when it does not).
#pragma once

#include "model/simulation_case.hpp"

namespace catenaria {

// The distance the leading pantograph runs on the line before the trailing one starts, m (as
// the EN 50318 reference case starts 10 m after the first support).
inline constexpr double kRunIn = 10.0;

// Sets c.operation.startX/endX and c.evaluation.windowStart/windowEnd/upliftSupports from the
// line (catenary 1) and the train's offsets; the speed, filter and everything else stay.
void fitRunToLine(SimulationCase& c);

}  // namespace catenaria
