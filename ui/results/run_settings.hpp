// The settings of a run that change its answer, in words, in one fixed order: integrator (with
// its mass matrix and HHT-α), finite-element length, time step, contact, moving window,
// low-pass filter, evaluation window, uplift supports and the run's extent. One list for the
// results window's inputs panel, the Compare runs table (a row per setting, the cells that
// differ between runs marked), the calculation note's page 1 and the tests; summary.json
// writes the same settings as numbers (db/result_export.cpp). GUI thread (translations).
#pragma once

#include <QList>
#include <QString>

#include "dynamics/simulation.hpp"
#include "model/simulation_case.hpp"

namespace catenaria::ui {

struct RunSetting {
    QString key;    // stable, untranslated: "integrator", "element", "time_step", "contact",
                    // "moving_window", "filter", "window", "uplift_supports", "run"
    QString label;  // "time step"
    QString value;  // "0.5 ms"
};

// r, when given, supplies what the run chose itself (the time step of an automatic step, the
// moving window's lengths by the wave rule).
QList<RunSetting> runSettings(const SimulationCase& c, const dynamics::SimulationResult* r);

// "integrator implicit Newmark …; elements ≤ 0.5 m; …": the list in one line.
QString runSettingsLine(const QList<RunSetting>& settings);

}  // namespace catenaria::ui
