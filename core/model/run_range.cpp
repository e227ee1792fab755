#include "model/run_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace catenaria {
namespace {

// The support position nearest to x.
double nearestSupport(const std::vector<double>& supports, double x) {
    double best = x, distance = std::numeric_limits<double>::infinity();
    for (double s : supports)
        if (std::abs(s - x) < distance) {
            distance = std::abs(s - x);
            best = s;
        }
    return best;
}

}  // namespace

void fitRunToLine(SimulationCase& c) {
    if (c.catenaries.empty() || c.catenaries.front().spans.empty())
        return;
    const std::vector<double> supports = c.catenaries.front().supportPositions();
    const double lineStart = supports.front(), lineEnd = supports.back();
    const double third = (lineEnd - lineStart) / 3.0;
    double from = nearestSupport(supports, lineStart + third);
    double to = nearestSupport(supports, lineEnd - third);
    if (to <= from) {  // a line of one or two spans: the middle third as it is
        from = lineStart + third;
        to = lineEnd - third;
    }
    c.evaluation.windowStart = from;
    c.evaluation.windowEnd = to;
    c.evaluation.upliftSupports.clear();
    for (double s : supports)
        if (s >= from - 1e-9 && s <= to + 1e-9)
            c.evaluation.upliftSupports.push_back(s);
    double maxOffset = 0.0;
    for (const auto& p : c.train)
        maxOffset = std::max(maxOffset, p.offset);
    // The trailing pantograph starts on the line, the leading one no later than the window.
    c.operation.startX = std::min(lineStart + maxOffset + kRunIn, from);
    // The last pantograph leaves the window before the run ends.
    c.operation.endX = to + maxOffset;
}

}  // namespace catenaria
