// The case of one run of a study, made the same way by every engine (the CLI's study folder,
// the GUI's Study page): the parameter point's case (the base case JSON patched at the swept
// paths and read by the one case reader) with the Monte Carlo sample's deviations realized on
// it (core/study/geometry_deviations), named "<study>-run-NNNN", without wire snapshots.
#pragma once

#include <QJsonObject>
#include <QStringList>
#include <optional>

#include "db/study_json.hpp"
#include "dynamics/simulation.hpp"
#include "study/geometry_deviations.hpp"

namespace catenaria::db {

// "operation.speed_kmh = 300, …": the swept paths with the values of a point.
QString describeStudyValues(const QStringList& paths, const std::vector<double>& values);

// The case of run `index` (0 ≤ index < runCount) of a checked study whose base is
// `canonicalBase` (canonicalCaseJson). nullopt with *error, one sentence naming the run's
// values (and sample), when they make the case invalid.
std::optional<SimulationCase> studyRunCase(const StudyReadResult& study,
                                           const QJsonObject& canonicalBase, int index,
                                           QString* error,
                                           study::RealizedDeviations* realized = nullptr);

// The statistics a study collects from a finished run of case c, as stored per run (study
// folder's result.json, the catalogue's study_runs.statistics): {"pantographs": [{"mean_N": …,
// …, "limit_ratio": …, "limit_statistic": "sigma_N", "checks_failed": n}], "uplift_mm": …},
// keys as study::statisticKey; the last three are the run's verdict of each pantograph
// (study::judgePantographs; limit_ratio null when the pantograph was not judged).
QJsonObject studyRunStatistics(const SimulationCase& c, const dynamics::SimulationResult& r);

// One run of a study as the summaries read it: done with its statistics, or failed with its
// one-sentence reason (not run yet: neither).
struct StudyRunRecord {
    int index = 0;
    bool done = false;
    QString error;
    QJsonObject statistics;  // studyRunStatistics when done
};

// What a study's statistics are of: n of N runs done, k failed (and the failed runs with their
// reasons), and per pantograph how close it came to its limits, the governing one named.
struct StudyAccount {
    int runs = 0, done = 0, failed = 0;
    std::vector<std::pair<int, QString>> failures;  // (run index, reason)
    struct Pantograph {
        double worstRatio = 0.0;  // NaN: never judged
        QString worstStatistic;   // statistic key of the worst ratio
        int worstRun = -1;        // run index
        int runsFailing = 0;      // runs done whose verdict fails this pantograph
    };
    std::vector<Pantograph> pantographs;
    int governing = -1;  // 0-based; -1: none judged
    // How runs are numbered in the sentences and the JSON: 1 on the Study page (its table),
    // 0 in a study folder (runs/0000, study.csv).
    int firstRunNumber = 1;
    int notRun() const { return runs - done - failed; }
};
StudyAccount accountStudy(const std::vector<StudyRunRecord>& runs, int pantographs);
// "6 of 8 runs done, 2 failed" (", 1 not run" when some were not run).
QString accountSentence(const StudyAccount& a);
// "governing pantograph: 2 (σ at 119 % of its limit in run 3; its verdict fails in 4 of 6
// runs done)"; empty when no pantograph was judged.
QString governingSentence(const StudyAccount& a);
// The failed runs, one line each: "run 3: <reason>".
QStringList failureLines(const StudyAccount& a);
// {"runs", "runs_done", "runs_failed", "failed_runs": [{"run", "reason"}], "governing_pantograph",
//  "pantograph_verdicts": [{"pantograph", "worst_limit_ratio", "worst_statistic", "worst_run",
//  "runs_failing_verdict"}], "summary"}; runs numbered from firstRunNumber, pantographs from 1.
QJsonObject accountJson(const StudyAccount& a);
// The words of the quantity a statistic key judges ("σ", "Fm", "Fm − 3σ", "contact loss").
QString limitedQuantityWords(const QString& statisticKey);

}  // namespace catenaria::db
