// The results of a run in a window of tabbed pages (paper section 7, Fig. 4–5): the five
// diagrams, the statistics with the EN 50318 / EN 50367 checks, and an animation (play, pause,
// scrub, vertical exaggeration). Plots zoom and pan (mouse) and export PNG, PDF and CSV.
#pragma once

#include <QWidget>
#include <memory>

#include "dynamics/simulation.hpp"
#include "model/simulation_case.hpp"
#include "ui/animation_frame.hpp"

class QTabWidget;
class QTableWidget;
class QSlider;
class QTimer;
class QCustomPlot;

namespace catenaria::ui {

class AnimationView : public QWidget {
  public:
    explicit AnimationView(QWidget* parent = nullptr);
    void setRun(const SimulationCase* c, const dynamics::SimulationResult* r);
    void setFrame(int k);
    void setExaggeration(double e);
    int frameCount() const;

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    const SimulationCase* m_case = nullptr;
    const dynamics::SimulationResult* m_result = nullptr;
    int m_frame = 0;
    AnimationOptions m_options;
};

class ResultsWindow : public QWidget {
    Q_OBJECT
  public:
    explicit ResultsWindow(QWidget* parent = nullptr);
    void setRun(const SimulationCase& c, std::shared_ptr<const dynamics::SimulationResult> r);
    // Overlays another result of the same case on the efforts diagram.
    void overlay(std::shared_ptr<const dynamics::SimulationResult> other, const QString& label);
    QTabWidget* tabs() const { return m_tabs; }
    QCustomPlot* plot(int i) const { return m_plots[i]; }
    QTableWidget* statistics() const { return m_stats; }

  private:
    void fillStatistics();
    void exportCurrent(const QString& format);
    SimulationCase m_case;
    std::shared_ptr<const dynamics::SimulationResult> m_result;
    QTabWidget* m_tabs = nullptr;
    QCustomPlot* m_plots[5] = {};
    QTableWidget* m_stats = nullptr;
    AnimationView* m_animation = nullptr;
    QSlider* m_scrub = nullptr;
    QTimer* m_timer = nullptr;
};

}  // namespace catenaria::ui
