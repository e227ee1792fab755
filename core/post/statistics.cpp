#include "post/statistics.hpp"

#include <algorithm>
#include <cmath>

#include "post/butterworth.hpp"

namespace catenaria::post {

ContactStatistics contactStatistics(const std::vector<double>& raw,
                                    const std::vector<double>& position, double fs, double fc,
                                    double a, double b, std::vector<double>* filteredOut) {
    const std::vector<double> f = lowpassZeroPhase(raw, fs, fc, 4);
    ContactStatistics s;
    double sum = 0.0, sum2 = 0.0;
    int loss = 0;
    s.max = -1e300;
    s.min = 1e300;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (position[i] < a || position[i] > b)
            continue;
        ++s.samples;
        sum += f[i];
        sum2 += f[i] * f[i];
        s.max = std::max(s.max, f[i]);
        s.min = std::min(s.min, f[i]);
        if (raw[i] <= 0.0)
            ++loss;
    }
    if (s.samples > 0) {
        s.mean = sum / s.samples;
        s.sigma = std::sqrt(std::max(0.0, sum2 / s.samples - s.mean * s.mean));
        s.statMax = s.mean + 3.0 * s.sigma;
        s.statMin = s.mean - 3.0 * s.sigma;
        s.lossPercent = 100.0 * loss / s.samples;
    } else {
        s.max = s.min = 0.0;
    }
    if (filteredOut)
        *filteredOut = f;
    return s;
}

}  // namespace catenaria::post
