// The statistics of compared runs side by side (issue 13, item 2): one row per quantity and
// pantograph, one column per run, and after every run but the first a Δ column (that run minus
// the first, in the quantity's unit). Every value judged by a criterion carries its run's
// verdict (post::assessRun of that run's case and result, the same as its Statistics tab): a
// mark ✔ / ✘ after the value, the cell's colour, the criteria in its tooltip, and the outcome
// in Qt::UserRole + 1 ("pass", "fail"; empty when the quantity has no criterion). The first
// column's Qt::UserRole holds the quantity's name, + 1 the pantograph (1-based; 0 line-wide),
// + 2 the post::Quantity as int. The row verdictRow() gives each run's verdict in words. Below
// it, the runs' settings that change the answer (ui/results/run_settings.hpp), one row each
// (settingRow(key)): a cell that differs from run 1 reads "≠ value", amber and bold, with
// Qt::UserRole + 1 "differs" (run 1's cell too when any run differs), else "same". Read-only.
#pragma once

#include <QTableWidget>
#include <vector>

#include "ui/results/compared_run.hpp"

namespace catenaria::ui {

class ComparisonTable : public QTableWidget {
    Q_OBJECT
  public:
    explicit ComparisonTable(QWidget* parent = nullptr);
    // runs[0] is the reference; an empty list clears the table.
    void setRuns(const std::vector<ComparedRun>& runs);
    // The row of quantity `name` (as the first column shows it) for pantograph p (1-based), or -1.
    int rowOf(const QString& name, int pantograph) const;
    // The row of the runs' verdicts (after the statistics), or -1 when empty.
    int verdictRow() const { return m_verdictRow; }
    // The row of run setting `key` (RunSetting::key), or -1.
    int settingRow(const QString& key) const;
    // The column of run k's values (0-based; 0 = the reference).
    static int valueColumn(int k) { return k == 0 ? 1 : 2 * k; }

  protected:
    void changeEvent(QEvent* e) override;

  private:
    void addSettingRows(const std::vector<ComparedRun>& runs);
    std::vector<ComparedRun> m_runs;
    int m_verdictRow = -1;
    QList<int> m_settingsRows;
};

}  // namespace catenaria::ui
