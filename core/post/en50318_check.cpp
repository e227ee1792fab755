#include "post/en50318_check.hpp"

#include <cmath>
#include <stdexcept>

namespace catenaria::post {

std::vector<MetricCheck> en50318Metrics(const dynamics::SimulationResult& r, double speedKmh) {
    const bool v250 = std::abs(speedKmh - 250.0) < 1e-6;
    if (!v250 && std::abs(speedKmh - 300.0) > 1e-6)
        throw std::invalid_argument("EN 50318:2002 ranges exist for 250 and 300 km/h only");
    const auto& s = r.pantographs.front().totalStats;
    struct Row {
        const char* name;
        double value, lo250, hi250, lo300, hi300, ref250, ref300;
        double tolRel, tolAbs;  // tolerance = tolAbs + tolRel·|ref|
    };
    const Row rows[] = {
        {"mean_N", s.mean, 110, 120, 110, 120, 116.1, 115.7, 0.01, 0},
        {"sigma_N", s.sigma, 26, 31, 32, 40, 30.61, 36.19, 0.02, 0},
        {"stat_max_N", s.statMax, 190, 210, 210, 230, 207.9, 224.3, 0.02, 0},
        {"stat_min_N", s.statMin, 20, 40, -5, 20, 24.3, 7.2, 0, 3},
        {"max_N", s.max, 175, 210, 190, 225, 194.2, 213.5, 0.02, 0},
        {"min_N", s.min, 50, 75, 30, 55, 53.8, 34.6, 0.02, 0},
        {"uplift_mm", r.maxUpliftAtEvaluatedSupports * 1e3, 48, 55, 55, 65, 55.0, 63.8, 0, 1},
        {"loss_percent", s.lossPercent, 0, 0, 0, 0, 0, 0, 0, 0},
    };
    std::vector<MetricCheck> out;
    for (const Row& row : rows) {
        MetricCheck m;
        m.name = row.name;
        m.value = row.value;
        m.min = v250 ? row.lo250 : row.lo300;
        m.max = v250 ? row.hi250 : row.hi300;
        // Ranges are stated to the digits given: a value on a bound passes.
        m.pass = m.value >= m.min - 1e-9 && m.value <= m.max + 1e-9;
        m.reference = v250 ? row.ref250 : row.ref300;
        m.tolerance = row.tolAbs + row.tolRel * std::abs(m.reference);
        m.agrees = std::abs(m.value - m.reference) <= m.tolerance + 1e-12;
        out.push_back(m);
    }
    return out;
}

}  // namespace catenaria::post
