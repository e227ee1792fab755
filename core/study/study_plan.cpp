#include "study/study_plan.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "study/irregularity.hpp"

namespace catenaria::study {

int pointCount(const StudyDefinition& d) {
    if (d.parameters.empty())
        return 1;
    if (d.combination == Combination::Zip)
        return static_cast<int>(d.parameters.front().values.size());
    long n = 1;
    for (const auto& p : d.parameters)
        n *= static_cast<long>(p.values.size());
    return static_cast<int>(n);
}

int runCount(const StudyDefinition& d) {
    return pointCount(d) * d.samples;
}

std::vector<double> pointValues(const StudyDefinition& d, int point) {
    std::vector<double> v(d.parameters.size());
    if (d.combination == Combination::Zip) {
        for (std::size_t i = 0; i < d.parameters.size(); ++i)
            v[i] = d.parameters[i].values.at(static_cast<std::size_t>(point));
        return v;
    }
    // Grid: the last parameter varies fastest.
    int rest = point;
    for (std::size_t i = d.parameters.size(); i-- > 0;) {
        const int n = static_cast<int>(d.parameters[i].values.size());
        v[i] = d.parameters[i].values[static_cast<std::size_t>(rest % n)];
        rest /= n;
    }
    return v;
}

RunSpec runSpec(const StudyDefinition& d, int index) {
    RunSpec r;
    r.index = index;
    r.point = index / d.samples;
    r.sample = index % d.samples;
    r.values = pointValues(d, r.point);
    return r;
}

std::vector<double> rangeValues(double from, double to, double step) {
    std::vector<double> v;
    if (!(step != 0.0) || !std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step) ||
        (to - from) / step < -1e-9)
        return v;
    // At most kMaxRuns + 1 values (so that a longer range is refused for its run count), the
    // count bounded before the conversion (a range to 1e62 found by fuzz_study).
    const double n = std::min(std::floor((to - from) / step + 1e-9), double(kMaxRuns));
    for (long k = 0; k <= static_cast<long>(n); ++k)
        v.push_back(from + static_cast<double>(k) * step);
    return v;
}

std::vector<std::string> validateStudy(const StudyDefinition& d) {
    std::vector<std::string> out;
    std::set<std::string> paths;
    for (std::size_t i = 0; i < d.parameters.size(); ++i) {
        const auto& p = d.parameters[i];
        const std::string where =
            "study: parameter " + std::to_string(i + 1) + " (\"" + p.path + "\")";
        if (p.values.empty())
            out.push_back(where + " has no values.");
        if (!paths.insert(p.path).second)
            out.push_back(where + " is swept twice.");
        for (double v : p.values)
            if (!std::isfinite(v)) {
                out.push_back(where + " has a value that is not a finite number.");
                break;
            }
        if (d.combination == Combination::Zip &&
            p.values.size() != d.parameters.front().values.size())
            out.push_back(where + " has " + std::to_string(p.values.size()) +
                          " values but \"combine\": \"zip\" needs as many as parameter 1 (" +
                          std::to_string(d.parameters.front().values.size()) + ").");
    }
    if (d.samples < 1)
        out.push_back("study: field \"samples\" must be at least 1.");
    if (d.samples > 1 && !d.deviations.any())
        out.push_back("study: field \"samples\" is " + std::to_string(d.samples) +
                      " but no deviation is given, so every sample would be the same run.");
    auto sigma = [&](const std::optional<double>& s, const char* key) {
        if (s && (!std::isfinite(*s) || *s < 0.0 || *s > 1.0))
            out.push_back(std::string("study: deviations: field \"") + key +
                          "\" must be within 0…1 m.");
    };
    sigma(d.deviations.dropperLengthSigma, "dropper_length_sigma_m");
    sigma(d.deviations.dropperPositionSigma, "dropper_position_sigma_m");
    sigma(d.deviations.supportHeightSigma, "support_height_sigma_m");
    if (d.deviations.irregularity)
        for (const auto& e : validateIrregularity(*d.deviations.irregularity))
            out.push_back("study: deviations: irregularity: " + e);
    if (d.statistics.empty())
        out.push_back("study: field \"statistics\" names no statistic.");
    if (out.empty()) {
        double runs = d.samples;
        for (const auto& p : d.parameters)
            runs *= d.combination == Combination::Grid ? static_cast<double>(p.values.size()) : 1;
        if (d.combination == Combination::Zip && !d.parameters.empty())
            runs *= static_cast<double>(d.parameters.front().values.size());
        if (runs > kMaxRuns)
            out.push_back("study: it expands into " + std::to_string(static_cast<long>(runs)) +
                          " runs, more than the limit of " + std::to_string(kMaxRuns) + ".");
    }
    return out;
}

}  // namespace catenaria::study
