// The line as built in CSV (issue 23; docs/case-format.md, "The line as built"):
//  - the dropper schedule written from the statics (statics/dropper_schedule.hpp), one row per
//    dropper, lengths in metres to 0.1 µm and to the millimetre for the installers;
//  - installed or measured dropper lengths read into a case as cut lengths: a header naming
//    the columns span, dropper and length_m (or the schedule's unstretched_length_m; optional
//    catenary and stitch_support, 1-based like the schedule), one row per dropper;
//  - a measured contact-wire height profile read as the line's designed geometry: a header
//    position_m, height_m (optional catenary), as a measuring car gives it.
// Lines starting with # are comments; cells are separated by commas. Every refusal is one
// sentence naming the file, the line and the reason; reading stops after five.
#pragma once

#include <QString>
#include <QStringList>
#include <vector>

#include "model/simulation_case.hpp"
#include "statics/dropper_schedule.hpp"

namespace catenaria::db {

QString scheduleCsv(const std::vector<statics::ScheduleRow>& rows);
// Writes the schedule; false with a one-sentence error when the file cannot be written.
bool writeScheduleCsv(const QString& path, const std::vector<statics::ScheduleRow>& rows,
                      QString* error);

struct CutLengthRow {
    int line = 0;            // line of the file
    int catenary = 0;        // 0-based
    int span = 0;            // 0-based; unused for a stitch dropper
    int dropper = 0;         // 0-based, in its span or its stitch wire
    int stitchSupport = -1;  // 0-based, or −1
    double length = 0.0;     // m
};

struct CutLengthsFile {
    std::vector<CutLengthRow> rows;
    QStringList errors;  // empty = ok
};

CutLengthsFile readCutLengths(const QString& path);
// Gives every dropper named in `rows` its cut length; returns the refusals (a dropper that the
// case does not have, named by its line), and changes nothing when there is one.
QStringList applyCutLengths(SimulationCase& c, const CutLengthsFile& file, const QString& name);

struct HeightPoint {
    int line = 0;
    int catenary = 0;
    double position = 0.0;  // m along the track
    double height = 0.0;    // m
};

struct HeightProfileFile {
    std::vector<HeightPoint> points;
    QStringList errors;
};

HeightProfileFile readHeightProfile(const QString& path);
// Sets the designed contact-wire height of every dropper of the profile's catenaries to the
// profile, linearly interpolated at the dropper (its pre-sag then unused); refuses a dropper
// outside the measured stretch, changing nothing.
QStringList applyHeightProfile(SimulationCase& c, const HeightProfileFile& file,
                               const QString& name);

}  // namespace catenaria::db
