// The "Process" of the paper (section 7): the case editor on tabbed pages — General, Line,
// Pantographs, Operation, Solver, Evaluation. Holds a copy of the case; every edit updates it,
// re-validates it (the message is shown under the pages and a run is refused while it is
// invalid) and emits edited() with the case before the edit, for the undo stack.
#pragma once

#include <QWidget>
#include <functional>
#include <optional>

#include "model/simulation_case.hpp"

class QTabWidget;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QDoubleSpinBox;
class QComboBox;
class QTableWidget;
class QSpinBox;

namespace catenaria::ui {

class LineElevationView;

class CaseEditor : public QWidget {
    Q_OBJECT
  public:
    explicit CaseEditor(QWidget* parent = nullptr);
    void setCase(const SimulationCase& c);
    const SimulationCase& currentCase() const { return m_case; }
    // Problems of the current case (empty when it can be run).
    QStringList problems() const;
    QTabWidget* tabs() const { return m_tabs; }
    // Where the Pantographs page picks catalogue pantographs from.
    using PantographSource = std::function<std::optional<PantographType>(const QString&)>;
    void setPantographCatalogue(const QStringList& names, PantographSource source);

  signals:
    void edited(const catenaria::SimulationCase& before);
    void validityChanged(bool valid);

  private:
    QWidget* buildGeneral();
    QWidget* buildLine();
    QWidget* buildPantographs();
    QWidget* buildOperation();
    QWidget* buildSolver();
    QWidget* buildEvaluation();
    void load();
    void fillSpans();
    void fillPantographs();
    void commit(const std::function<void(SimulationCase&)>& change);
    void revalidate();

    SimulationCase m_case;
    bool m_loading = false;
    QTabWidget* m_tabs = nullptr;
    QLabel* m_problems = nullptr;
    QLineEdit* m_name = nullptr;
    QPlainTextEdit* m_description = nullptr;
    QComboBox* m_catenary = nullptr;
    QDoubleSpinBox *m_cwTension = nullptr, *m_mwTension = nullptr, *m_alpha = nullptr,
                   *m_beta = nullptr;
    QTableWidget* m_spans = nullptr;
    LineElevationView* m_elevation = nullptr;
    QTableWidget* m_pantos = nullptr;
    QComboBox* m_pantoPicker = nullptr;
    PantographSource m_pantoSource;
    QDoubleSpinBox *m_speed = nullptr, *m_start = nullptr, *m_end = nullptr;
    QComboBox *m_integrator = nullptr, *m_contact = nullptr;
    QDoubleSpinBox *m_element = nullptr, *m_step = nullptr, *m_kc = nullptr, *m_hht = nullptr,
                   *m_snapshots = nullptr, *m_output = nullptr;
    QLabel* m_stable = nullptr;
    QDoubleSpinBox *m_winStart = nullptr, *m_winEnd = nullptr, *m_filter = nullptr;
};

// Elevation drawing of the line (supports, droppers, wires at their designed heights) that
// follows the edits.
class LineElevationView : public QWidget {
  public:
    explicit LineElevationView(QWidget* parent = nullptr) : QWidget(parent) {
        setMinimumHeight(160);
    }
    void setCase(const SimulationCase* c) {
        m_case = c;
        update();
    }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    const SimulationCase* m_case = nullptr;
};

}  // namespace catenaria::ui
