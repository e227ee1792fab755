// The Evaluation page: the window along the line where statistics are taken, the filter, and
// the supports where the uplift is measured (by support number, as on the elevation drawing;
// stored in the case as positions along the track, m, which follow their supports when spans
// are edited: core/model/support_refs.hpp).
#pragma once

#include "ui/editor/editor_page.hpp"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace catenaria::ui {

class EvaluationPage : public EditorPage {
    Q_OBJECT
  public:
    explicit EvaluationPage(QWidget* parent = nullptr);
    void load(const SimulationCase& c) override;
    void caseEdited(const SimulationCase& c) override { refresh(c); }
    std::vector<Field> messageFields() const override;
    QStringList inputProblems() const override;

    // "6, 7" for supports 6 and 7 of the first catenary, "2:3" for support 3 of the second,
    // "361.5 m" for a position; the text of the uplift field for the case's points.
    static QString upliftText(const SimulationCase& c);
    // A new case: the window and the uplift supports are set from its line (and follow it
    // until they are edited); the page says so.
    void setFollowsLine(bool follows);

  private:
    void refresh(const SimulationCase& c);
    void upliftEdited();

    QDoubleSpinBox *m_winStart = nullptr, *m_winEnd = nullptr, *m_filter = nullptr;
    QLineEdit* m_uplift = nullptr;
    QLabel* m_upliftAt = nullptr;
    QLabel* m_followsLine = nullptr;
    SimulationCase m_case;  // the case last loaded (support positions)
    QString m_upliftProblem;
};

}  // namespace catenaria::ui
