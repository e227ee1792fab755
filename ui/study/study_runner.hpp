// Runs a study in the background of the GUI: every run's case is made first (db/study_runs, as
// the command line makes them, so a run is refused the same way: a refused run is a failed run
// with its reason, the others still run), then the runs go on the
// global thread pool (one per core), each a plain runSimulation. Progress after every finished
// run; cancel stops the runs going (their progress callback returns false) and skips the rest.
// Results are identical whatever the number of threads (the banded factor choice is fixed, as
// for the command-line engines).
#pragma once

#include <QFutureWatcher>
#include <QJsonObject>
#include <QObject>
#include <atomic>
#include <memory>
#include <vector>

#include "db/study_json.hpp"
#include "dynamics/simulation.hpp"

namespace catenaria::ui {

struct StudyRunOutcome {
    int index = 0;
    std::vector<double> values;  // the swept parameters' values
    int sample = 0;
    SimulationCase runCase;
    bool ok = false;
    QString error;           // one sentence when the run failed or was cancelled
    bool cancelled = false;  // not run: the study was cancelled (not a failure of the run)
    QJsonObject statistics;  // db::studyRunStatistics
    double solverSeconds = 0.0;
    std::shared_ptr<const dynamics::SimulationResult> result;
};

class StudyRunner : public QObject {
    Q_OBJECT
  public:
    explicit StudyRunner(QObject* parent = nullptr);
    ~StudyRunner() override;
    // Makes every run's case and starts the runs. False with *error (one sentence) when the
    // study cannot be expanded (a path the case does not have: then nothing runs).
    bool start(const SimulationCase& base, const db::StudyReadResult& study, QString* error);
    void cancel();
    bool busy() const { return m_watcher.isRunning(); }
    bool cancelled() const { return m_cancel; }
    // Finished runs, in run order (complete once `finished` is emitted).
    const std::vector<StudyRunOutcome>& outcomes() const { return m_outcomes; }
    int runCount() const { return static_cast<int>(m_outcomes.size()); }

  signals:
    void progress(int done, int total);
    void finished();

  private:
    QFutureWatcher<StudyRunOutcome> m_watcher;
    std::vector<StudyRunOutcome> m_outcomes;
    std::shared_ptr<std::atomic<bool>> m_cancelFlag;
    bool m_cancel = false;
};

}  // namespace catenaria::ui
