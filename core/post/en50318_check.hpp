// EN 50318:2002 verdict: the eight quantities of the reference case against the accepted
// ranges (shared/reference/en50318-2002.md, tag [C]) and the code-to-code values of an
// independent implementation with their tolerances.
#pragma once

#include <string>
#include <vector>

#include "dynamics/simulation.hpp"

namespace catenaria::post {

struct MetricCheck {
    std::string
        name;  // mean_N, sigma_N, stat_max_N, stat_min_N, max_N, min_N, uplift_mm, loss_percent
    double value = 0.0;
    double min = 0.0, max = 0.0;  // accepted range
    bool pass = false;
    double reference = 0.0;  // code-to-code value
    double tolerance = 0.0;  // absolute tolerance for agreement with it
    bool agrees = false;
};

// The eight metrics of a result (first pantograph, total force) in the standard's names.
std::vector<MetricCheck> en50318Metrics(const dynamics::SimulationResult& r, double speedKmh);

}  // namespace catenaria::post
