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

namespace {

Statistic statisticOf(post::Quantity q) {
    switch (q) {
        case post::Quantity::MeanForce:
            return Statistic::Mean;
        case post::Quantity::StandardDeviation:
            return Statistic::Sigma;
        case post::Quantity::StatisticalMaximum:
            return Statistic::StatMax;
        case post::Quantity::StatisticalMinimum:
            return Statistic::StatMin;
        case post::Quantity::MaximumForce:
            return Statistic::Max;
        case post::Quantity::MinimumForce:
            return Statistic::Min;
        case post::Quantity::Uplift:
            return Statistic::UpliftMm;
        case post::Quantity::ContactLoss:
            return Statistic::LossPercent;
    }
    return Statistic::Sigma;
}

}  // namespace

std::vector<PantographJudgement> judgePantographs(const SimulationCase& c,
                                                  const dynamics::SimulationResult& r) {
    std::vector<PantographJudgement> out(r.pantographs.size());
    for (auto& j : out)
        j.worstRatio = std::numeric_limits<double>::quiet_NaN();
    const post::Verdict v = post::assessRun(c, r);
    for (const post::PantographVerdict& pv : v.pantographs) {
        if (pv.pantograph < 0 || pv.pantograph >= static_cast<int>(out.size()))
            continue;
        auto& j = out[static_cast<std::size_t>(pv.pantograph)];
        j.checksFailed = pv.failures;
        if (pv.decisive >= 0) {
            j.worstRatio = pv.utilisation;
            j.worst = statisticOf(v.checks[static_cast<std::size_t>(pv.decisive)].quantity);
        }
    }
    return out;
}

int governingPantograph(const std::vector<PantographJudgement>& overRuns) {
    int best = -1;
    for (std::size_t p = 0; p < overRuns.size(); ++p) {
        const auto& x = overRuns[p];
        if (std::isnan(x.worstRatio))
            continue;
        const auto& b = overRuns[static_cast<std::size_t>(std::max(best, 0))];
        if (best < 0 || x.checksFailed > b.checksFailed ||
            (x.checksFailed == b.checksFailed && x.worstRatio > b.worstRatio))
            best = static_cast<int>(p);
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
