#include "post/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace catenaria::post {
namespace {

struct Biquad {
    double b0, b1, b2, a1, a2;
};

std::vector<Biquad> design(double fs, double fc, int order) {
    const double k = std::tan(std::numbers::pi * fc / fs);
    std::vector<Biquad> out;
    for (int i = 0; i < order / 2; ++i) {
        // Pole pair i of the analogue prototype: Q = 1 / (2 cos θ), θ = π(2i+1)/(2n).
        const double q = 1.0 / (2.0 * std::cos(std::numbers::pi * (2 * i + 1) / (2.0 * order)));
        const double norm = 1.0 / (1.0 + k / q + k * k);
        Biquad b;
        b.b0 = k * k * norm;
        b.b1 = 2.0 * b.b0;
        b.b2 = b.b0;
        b.a1 = 2.0 * (k * k - 1.0) * norm;
        b.a2 = (1.0 - k / q + k * k) * norm;
        out.push_back(b);
    }
    return out;
}

// One pass through the cascade (transposed direct form II), starting in the steady state of
// the first sample (unit DC gain).
void pass(std::vector<double>& x, const std::vector<Biquad>& sections) {
    for (const Biquad& s : sections) {
        const double x0 = x.front();
        double z2 = (s.b2 - s.a2) * x0;
        double z1 = (s.b1 - s.a1) * x0 + z2;
        for (double& v : x) {
            const double in = v;
            const double y = s.b0 * in + z1;
            z1 = s.b1 * in - s.a1 * y + z2;
            z2 = s.b2 * in - s.a2 * y;
            v = y;
        }
    }
}

}  // namespace

std::vector<double> lowpassZeroPhase(const std::vector<double>& x, double fs, double fc,
                                     int order) {
    if (order < 2 || order % 2)
        throw std::invalid_argument("Butterworth order must be even");
    if (!(fc > 0.0) || !(fc < 0.5 * fs))
        throw std::invalid_argument("Butterworth cut-off must lie in (0, fs/2)");
    if (x.size() < 2)
        return x;
    const auto sections = design(fs, fc, order);
    const std::size_t pad = std::min<std::size_t>(3 * (order + 1), x.size() - 1);
    std::vector<double> y;
    y.reserve(x.size() + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i)
        y.push_back(2.0 * x.front() - x[i]);
    y.insert(y.end(), x.begin(), x.end());
    for (std::size_t i = 1; i <= pad; ++i)
        y.push_back(2.0 * x.back() - x[x.size() - 1 - i]);
    pass(y, sections);
    std::reverse(y.begin(), y.end());
    pass(y, sections);
    std::reverse(y.begin(), y.end());
    return {y.begin() + static_cast<long>(pad), y.end() - static_cast<long>(pad)};
}

}  // namespace catenaria::post
