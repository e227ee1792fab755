#include "ui/export/export_file_name.hpp"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>

#include "ui/language.hpp"

namespace catenaria::ui {

QString portableFileName(const QString& name) {
    QString out;
    for (const QChar ch : name)
        out += ch.unicode() < 32 || QStringLiteral("/\\:*?\"<>|").contains(ch) ? QChar('-') : ch;
    out = out.simplified();
    // Windows drops trailing dots and spaces, and a leading dot hides a file on Unix.
    while (!out.isEmpty() && (out.front() == '.' || out.front() == ' '))
        out.remove(0, 1);
    while (!out.isEmpty() && (out.back() == '.' || out.back() == ' '))
        out.chop(1);
    if (out.size() > 180)
        out = out.left(180).trimmed();
    static const QRegularExpression reserved(
        QStringLiteral("^(CON|PRN|AUX|NUL|COM[1-9]|LPT[1-9])$"),
        QRegularExpression::CaseInsensitiveOption);
    if (reserved.match(out).hasMatch())
        out += '_';
    return out.isEmpty() ? QStringLiteral("export") : out;
}

QString exportFileName(const QString& caseName, double speedKmh, const QString& what,
                       const QString& extension) {
    const QString speed = interfaceLocale().toString(speedKmh, 'f', 0);
    return portableFileName(QStringLiteral("%1 – %2 kmh – %3").arg(caseName, speed, what)) + "." +
           extension;
}

QString lastExportFolder() {
    const QString kept = QSettings().value("export/folder").toString();
    if (!kept.isEmpty() && QFileInfo(kept).isDir())
        return kept;
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return documents.isEmpty() ? QDir::homePath() : documents;
}

void rememberExportFolder(const QString& chosenPath) {
    if (!chosenPath.isEmpty())
        QSettings().setValue("export/folder", QFileInfo(chosenPath).absolutePath());
}

QString proposedExportPath(const QString& caseName, double speedKmh, const QString& what,
                           const QString& extension) {
    return QDir(lastExportFolder()).filePath(exportFileName(caseName, speedKmh, what, extension));
}

}  // namespace catenaria::ui
