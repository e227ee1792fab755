// The PDF calculation report of a run: title page (case, description, date, software version);
// inputs (catenaries with their span tables, pantographs, speed, solver settings); static
// results (dropper lengths, elasticity plot); the five diagrams; the statistics with the
// EN 50318 / EN 50367 checks; the run time. The same for the command line and the GUI.
// GUI thread (it renders QCustomPlot widgets offscreen).
#pragma once

#include <QString>

#include "dynamics/simulation.hpp"
#include "model/simulation_case.hpp"

namespace catenaria::ui {

struct ReportInfo {
    int pages = 0;
};

bool writeReport(const SimulationCase& c, const dynamics::SimulationResult& r, const QString& path,
                 ReportInfo* info, QString* error);

}  // namespace catenaria::ui
