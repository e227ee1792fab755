// Results to files: summary.json (statistics per pantograph and contact element, solver
// settings, timings) and CSV time series. Shared by the command line and the GUI.
#pragma once

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include "dynamics/simulation.hpp"
#include "model/simulation_case.hpp"

namespace catenaria::db {

// The EN 50318 quantities of a statistics block, named as `validate` names them.
QJsonArray metricsJson(const post::ContactStatistics& s, double upliftMm);

QJsonObject summaryJson(const SimulationCase& c, const dynamics::SimulationResult& r);

// Writes summary.json, contact_force.csv (every step) and motion.csv (output samples) into
// dir. Returns false with *error set when a file cannot be written.
bool writeRunOutputs(const SimulationCase& c, const dynamics::SimulationResult& r,
                     const QString& dir, QString* error);

}  // namespace catenaria::db
