// The statistics a study collects from each run, per pantograph, and the summaries of a set of
// samples (percentiles, histograms). Units as users read them: N for forces, % for the contact
// loss, mm for the uplift. Pure functions, thread-safe.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynamics/simulation.hpp"
#include "model/simulation_case.hpp"

namespace catenaria::study {

enum class Statistic {
    Mean,         // Fm, N
    Sigma,        // σ, N
    StatMax,      // Fm + 3σ, N
    StatMin,      // Fm − 3σ, N
    Max,          // largest filtered force, N
    Min,          // smallest filtered force, N
    LossPercent,  // contact loss, %
    UpliftMm,     // largest uplift at the evaluated supports, mm (line-wide)
};

std::vector<Statistic> allStatistics();
// The key used in study files and tables: "mean_N", "sigma_N", "stat_max_N", "stat_min_N",
// "max_N", "min_N", "loss_percent", "uplift_mm" (the names `validate` uses).
std::string statisticKey(Statistic s);
std::optional<Statistic> statisticFromKey(const std::string& key);
bool isLineWide(Statistic s);  // the same value for every pantograph

// The value of statistic s for pantograph p (0-based) of a finished run.
double statisticValue(const dynamics::SimulationResult& r, int pantograph, Statistic s);

// One pantograph's share of a finished run's verdict (post::assessRun, its PantographVerdict):
// its failed checks, its largest utilisation of a limit (σ / 0.3·Fm, Fm / Fm,max, 3σ / Fm,
// loss / NQ; above 1 the check fails) and the statistic of that check. NaN ratio for a
// pantograph that was not judged (it never crossed the evaluation window).
struct PantographJudgement {
    int checksFailed = 0;
    double worstRatio = 0.0;
    Statistic worst = Statistic::Sigma;
};
std::vector<PantographJudgement> judgePantographs(const SimulationCase& c,
                                                  const dynamics::SimulationResult& r);

// The governing pantograph of a study (0-based), by the verdict's own rule summed over the runs
// done: the most failed checks, then the largest utilisation. checksFailed[p] is the sum over
// the runs, worstRatio[p] the largest (NaN: never judged, skipped). -1 when none was judged.
int governingPantograph(const std::vector<PantographJudgement>& overRuns);

// Percentile p ∈ [0, 100] of the values, linear between order statistics (Hyndman–Fan type 7,
// as numpy's default). NaN for an empty set.
double percentile(std::vector<double> values, double p);

struct Histogram {
    double lower = 0.0, width = 0.0;  // first bin [lower, lower + width)
    std::vector<int> counts;
};
// Equal-width bins over [min, max] of the values (the last bin closed); `bins` ≥ 1.
Histogram histogram(const std::vector<double>& values, int bins);

}  // namespace catenaria::study
