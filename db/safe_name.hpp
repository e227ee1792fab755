// The one rule for every name that becomes part of a path (a case's default run folder
// out/<case>, a study's default folder out/<study>, the export file names the dialogs propose,
// backup and report file names built from a name): the result is a single path component that
// is valid on every platform and cannot leave the folder it is joined to.
//
// - no / \ : * ? " < > | and no control or format characters (newline, NUL, tab, DEL,
//   bidirectional overrides): each becomes "-"; runs of white space become one space;
// - no leading or trailing dot or space (so never "." nor "..", never a hidden file, and what
//   Windows would silently drop is dropped here);
// - no reserved Windows device name (CON, PRN, AUX, NUL, COM1-9, LPT1-9, also before an
//   extension: "nul.txt"): "_" is appended to it;
// - at most kMaxSafeNameBytes bytes in UTF-8 (file systems allow 255 bytes; the rest is left
//   for an extension or a suffix), cut between characters, never inside one;
// - `fallback` when nothing is left.
#pragma once

#include <QString>

namespace catenaria::db {

inline constexpr int kMaxSafeNameBytes = 180;

QString safePathName(const QString& name, const QString& fallback);

}  // namespace catenaria::db
