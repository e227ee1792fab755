// One tolerance helper for all numeric tests: |a − b| <= abs + rel·|b|.
#pragma once

#include <cmath>

namespace catenaria::test {

inline bool near(double a, double b, double abs, double rel = 0.0) {
    return std::abs(a - b) <= abs + rel * std::abs(b);
}

// Observed order of convergence from errors at two resolutions h and h/ratio.
inline double observedOrder(double errCoarse, double errFine, double ratio = 2.0) {
    return std::log(errCoarse / errFine) / std::log(ratio);
}

}  // namespace catenaria::test
