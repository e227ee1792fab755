// The Solver page: integrator, element length, time step (and the explicit stable step on
// request), contact method, HHT-α, output sampling, and the moving window of long lines
// (core/dynamics/moving_window.hpp) with the lengths its wave rule gives for this case.
#pragma once

#include "ui/editor/editor_page.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace catenaria::ui {

class SolverPage : public EditorPage {
    Q_OBJECT
  public:
    explicit SolverPage(QWidget* parent = nullptr);
    void load(const SimulationCase& c) override;
    std::vector<Field> messageFields() const override;
    void caseEdited(const SimulationCase& c) override;

  private:
    void showWindowLengths();

    const SimulationCase* m_case = nullptr;
    QComboBox *m_integrator = nullptr, *m_contact = nullptr;
    QDoubleSpinBox *m_element = nullptr, *m_step = nullptr, *m_kc = nullptr, *m_hht = nullptr,
                   *m_snapshots = nullptr, *m_output = nullptr;
    QCheckBox* m_window = nullptr;
    QDoubleSpinBox *m_windowEps = nullptr, *m_windowAhead = nullptr, *m_windowBehind = nullptr;
    QLabel *m_stable = nullptr, *m_windowRule = nullptr;
};

}  // namespace catenaria::ui
