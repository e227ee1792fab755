#include "db/catalogue_report.hpp"

#include <QDir>
#include <QFile>
#include <QTextStream>

namespace catenaria::db {
namespace {

QString quoted(const QString& s) {
    if (!s.contains(',') && !s.contains('"') && !s.contains('\n'))
        return s;
    QString q = s;
    q.replace('"', "\"\"");
    return '"' + q + '"';
}

}  // namespace

bool writeTableCsv(Catalogue& c, const QString& table, const QString& dir, QString* error) {
    const auto rows = c.list(table, error);
    if (!rows)
        return false;
    QDir().mkpath(dir);
    QFile f(QDir(dir).filePath(table + ".csv"));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
        if (error)
            *error = QObject::tr("%1: cannot be written (%2).").arg(f.fileName(), f.errorString());
        return false;
    }
    QTextStream out(&f);
    QStringList header = rows->isEmpty() ? QStringList{"name"} : rows->front().keys();
    header.removeAll("name");
    header.prepend("name");
    QStringList h;
    for (const auto& k : header)
        h << quoted(k);
    out << h.join(',') << '\n';
    for (const auto& r : *rows) {
        QStringList cells;
        for (const auto& k : header)
            cells << quoted(r.value(k).toString());
        out << cells.join(',') << '\n';
    }
    return true;
}

}  // namespace catenaria::db
