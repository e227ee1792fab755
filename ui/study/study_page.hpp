// The Study page of the case editor: runs the open case many times — one parameter swept over
// a range, or Monte Carlo samples of geometry deviations (dropper length and position errors,
// support height errors, a vertical contact-wire irregularity) — in the background with
// progress and cancel, then shows the chosen statistic against the parameter (median and
// 5–95 % band with samples) with the EN 50367 / TSI limits, and a table of every run, for the
// pantograph chosen (every pantograph is judged; the governing one is named in the summary and
// shown first). The summary says "n of N runs done, k failed" and lists the failed runs with
// their reasons; the chart and histogram titles repeat it. The study runs the editor's case as
// it is (unsaved edits included) and is stored in the catalogue with its own copy of that case:
// the catalogue's case changes only on Save. A stored study reopens with its table and chart;
// a run opens in the results window (recomputed from its stored case when not in memory). The study
// itself is a study file (docs/study-format.md) read by the one study reader, so the GUI and
// `catenaria-cli study` accept and expand it the same way.
#pragma once

#include <QJsonObject>
#include <memory>

#include "db/catalogue.hpp"
#include "db/study_runs.hpp"
#include "ui/editor/editor_page.hpp"
#include "ui/study/study_runner.hpp"

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QCustomPlot;

namespace catenaria::ui {

class StudyPage : public EditorPage {
    Q_OBJECT
  public:
    explicit StudyPage(QWidget* parent = nullptr);
    void load(const SimulationCase& c) override;
    // The study runs the case as it is in the editor, unsaved edits included.
    void caseEdited(const SimulationCase& c) override { m_case = c; }
    void setCatalogue(db::Catalogue* catalogue) override;

    // The study file the page's inputs describe (format "catenaria-study").
    QJsonObject studyJson() const;
    // Starts the study (as the Run study button does); false with the reason shown.
    bool runStudy();
    void cancelStudy();
    bool busy() const { return m_runner.busy(); }
    // Shows a study stored in the catalogue.
    bool showStoredStudy(const QString& name);
    // The runs shown in the table (computed or stored).
    const std::vector<StudyRunOutcome>& runs() const { return m_runs; }
    QString status() const;
    // "n of N runs done, k failed", the governing pantograph and the failed runs (as shown).
    QString summary() const;
    const db::StudyAccount& account() const { return m_account; }
    // The pantograph (0-based) whose statistics the chart and the table show.
    int shownPantograph() const;

  signals:  // A run to show in the results window.
    void openRun(const catenaria::SimulationCase& c,
                 std::shared_ptr<const catenaria::dynamics::SimulationResult> r);
    void studyFinished();

  private:
    void modeChanged();
    void finished();
    void showRuns();
    void drawChart();
    void openRunAt(int row);
    void refreshStored();

    void fillPantographs(int count);
    void showSummary();

    SimulationCase m_case;
    SimulationCase m_ranCase;  // the editor's case when the study started: stored with it
    QJsonObject m_definition;  // the study file of the runs shown
    db::StudyReadResult m_study;
    db::StudyAccount m_account;
    StudyRunner m_runner;
    std::vector<StudyRunOutcome> m_runs;
    QStringList m_paths;  // swept paths of the runs shown
    QComboBox* m_mode = nullptr;
    QLineEdit* m_name = nullptr;
    QGroupBox* m_sweep = nullptr;
    QGroupBox* m_monteCarlo = nullptr;
    QComboBox* m_parameter = nullptr;
    QDoubleSpinBox *m_from = nullptr, *m_to = nullptr, *m_step = nullptr;
    QSpinBox *m_samples = nullptr, *m_seed = nullptr;
    QDoubleSpinBox *m_dropperLength = nullptr, *m_dropperPosition = nullptr,
                   *m_supportHeight = nullptr, *m_irregularity = nullptr,
                   *m_minWavelength = nullptr, *m_maxWavelength = nullptr;
    QComboBox* m_statistic = nullptr;
    QComboBox* m_pantograph = nullptr;
    QLabel* m_summary = nullptr;
    QPushButton *m_run = nullptr, *m_cancel = nullptr, *m_openStored = nullptr;
    QComboBox* m_stored = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QCustomPlot* m_chart = nullptr;
    QTableWidget* m_table = nullptr;
};

}  // namespace catenaria::ui
