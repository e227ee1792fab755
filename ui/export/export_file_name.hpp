// The file names the export dialogs propose (File ▸ Export report… / video…, the results'
// Export PNG… / PDF… / CSV…): named after the case and the run, "<case> – <speed> kmh –
// <what>.<ext>" (e.g. "en50318-2002-250 – 250 kmh – report.pdf"), in the folder the user last
// exported into (kept in the settings; at first the user's documents folder).
//
// File-name rules of every platform are kept, so a name proposed on Linux also works on a
// Windows share: no / \ : * ? " < > | or control characters (each becomes "-"), no leading
// or trailing dot or space, no reserved Windows device name (CON, NUL, COM1, …), at most
// 180 characters before the extension. "km/h" is written "kmh" for that reason. GUI thread.
#pragma once

#include <QString>

namespace catenaria::ui {

// `name` made a valid file name on every platform (rules above); never empty ("export").
QString portableFileName(const QString& name);
// "<case> – <speed> kmh – <what>.<extension>", portable, the speed in whole km/h in the
// interface's digits.
QString exportFileName(const QString& caseName, double speedKmh, const QString& what,
                       const QString& extension);
// The folder of the last export (settings "export/folder"), else the documents folder.
QString lastExportFolder();
// Remembers the folder of `chosenPath` for the next export.
void rememberExportFolder(const QString& chosenPath);
// lastExportFolder() joined with exportFileName(…): what the save dialog proposes.
QString proposedExportPath(const QString& caseName, double speedKmh, const QString& what,
                           const QString& extension);

}  // namespace catenaria::ui
