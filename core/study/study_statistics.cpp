#include "study/study_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "post/verdict.hpp"

namespace catenaria::study {

std::vector<Statistic> allStatistics() {
    return {Statistic::Mean, Statistic::Sigma, Statistic::StatMax,     Statistic::StatMin,
            Statistic::Max,  Statistic::Min,   Statistic::LossPercent, Statistic::UpliftMm};
}

std::string statisticKey(Statistic s) {
    switch (s) {
        case Statistic::Mean:
            return "mean_N";
        case Statistic::Sigma:
            return "sigma_N";
        case Statistic::StatMax:
            return "stat_max_N";
        case Statistic::StatMin:
            return "stat_min_N";
        case Statistic::Max:
            return "max_N";
        case Statistic::Min:
            return "min_N";
        case Statistic::LossPercent:
            return "loss_percent";
        case Statistic::UpliftMm:
            return "uplift_mm";
    }
    return {};
}

std::optional<Statistic> statisticFromKey(const std::string& key) {
    for (Statistic s : allStatistics())
        if (statisticKey(s) == key)
            return s;
    return std::nullopt;
}

bool isLineWide(Statistic s) {
    return s == Statistic::UpliftMm;
}

double statisticValue(const dynamics::SimulationResult& r, int pantograph, Statistic s) {
    if (s == Statistic::UpliftMm)
        return r.maxUpliftAtEvaluatedSupports * 1e3;
    const auto& t = r.pantographs.at(static_cast<std::size_t>(pantograph)).totalStats;
    switch (s) {
        case Statistic::Mean:
            return t.mean;
        case Statistic::Sigma:
            return t.sigma;
        case Statistic::StatMax:
            return t.statMax;
        case Statistic::StatMin:
            return t.statMin;
        case Statistic::Max:
            return t.max;
        case Statistic::Min:
            return t.min;
        case Statistic::LossPercent:
            return t.lossPercent;
        case Statistic::UpliftMm:
            break;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

std::vector<PantographJudgement> judgePantographs(const SimulationCase& c,
                                                  const dynamics::SimulationResult& r) {
    std::vector<PantographJudgement> out(r.pantographs.size());
    for (auto& j : out)
        j.worstRatio = std::numeric_limits<double>::quiet_NaN();
    const post::Verdict v = post::assessRun(c, r);
    for (const post::Check& k : v.checks) {
        if (k.pantograph < 0 || k.pantograph >= static_cast<int>(out.size()))
            continue;
        const auto& t = r.pantographs[static_cast<std::size_t>(k.pantograph)].totalStats;
        double ratio = std::numeric_limits<double>::quiet_NaN();
        Statistic s = Statistic::Sigma;
        switch (k.quantity) {
            case post::Quantity::MeanForce:
                s = Statistic::Mean;
                break;
            case post::Quantity::StandardDeviation:
                s = Statistic::Sigma;
                break;
            case post::Quantity::StatisticalMinimum:
                // Fm − 3σ > 0: the share 3σ / Fm of the mean the fluctuation takes.
                s = Statistic::StatMin;
                ratio =
                    t.mean > 0.0 ? 3.0 * t.sigma / t.mean : std::numeric_limits<double>::infinity();
                break;
            case post::Quantity::ContactLoss:
                s = Statistic::LossPercent;
                break;
            default:
                continue;  // EN 50318 ranges: judged, but not a limit to approach
        }
        if (k.basis == post::Basis::En50318Range)
            continue;
        if (std::isnan(ratio))
            ratio = k.upper > 0.0 && std::isfinite(k.upper)
                        ? k.value / k.upper
                        : std::numeric_limits<double>::infinity();
        auto& j = out[static_cast<std::size_t>(k.pantograph)];
        j.checksFailed += k.passed() ? 0 : 1;
        if (std::isnan(j.worstRatio) || ratio > j.worstRatio) {
            j.worstRatio = ratio;
            j.worst = s;
        }
    }
    return out;
}

int governingPantograph(const std::vector<std::vector<double>>& ratios) {
    int best = -1;
    double bestRatio = -std::numeric_limits<double>::infinity();
    int bestFailing = -1;
    for (std::size_t p = 0; p < ratios.size(); ++p) {
        double worst = -std::numeric_limits<double>::infinity();
        int failing = 0;
        bool any = false;
        for (double x : ratios[p]) {
            if (std::isnan(x))
                continue;
            any = true;
            worst = std::max(worst, x);
            failing += x > 1.0 ? 1 : 0;
        }
        if (!any)
            continue;
        if (best < 0 || worst > bestRatio || (worst == bestRatio && failing > bestFailing)) {
            best = static_cast<int>(p);
            bestRatio = worst;
            bestFailing = failing;
        }
    }
    return best;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty())
        return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const double h = (static_cast<double>(v.size()) - 1.0) * std::clamp(p, 0.0, 100.0) / 100.0;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Histogram histogram(const std::vector<double>& values, int bins) {
    Histogram h;
    bins = std::max(1, bins);
    h.counts.assign(static_cast<std::size_t>(bins), 0);
    if (values.empty())
        return h;
    const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
    h.lower = *mn;
    // A set of equal values still gets a visible bin.
    const double span = *mx > *mn ? *mx - *mn : std::max(1e-9, std::abs(*mn) * 1e-3);
    h.width = span / bins;
    for (double v : values) {
        auto b = static_cast<int>(std::floor((v - h.lower) / h.width));
        ++h.counts[static_cast<std::size_t>(std::clamp(b, 0, bins - 1))];
    }
    return h;
}

}  // namespace catenaria::study
