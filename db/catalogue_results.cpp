// The stored results of a catalogue as a run list and one result by id (issue 13, item 2):
// Catalogue::listResults and Catalogue::loadResult. The case is read from the result's settings
// (the case as it was run), not from the cases table, so an edited case keeps its old runs.
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlError>
#include <QSqlQuery>

#include "db/case_json.hpp"
#include "db/catalogue.hpp"
#include "db/result_export.hpp"
#include "db/result_snapshots.hpp"
#include "db/sql_support.hpp"

namespace catenaria::db {
namespace {

Catalogue::ResultInfo infoFrom(qint64 id, const QString& caseName, const QString& created,
                               double wall, const QJsonObject& caseJson) {
    Catalogue::ResultInfo info;
    info.id = id;
    info.caseName = caseName;
    info.createdAt = QDateTime::fromString(created, Qt::ISODate);
    info.createdAt.setTimeSpec(Qt::UTC);
    info.wallSeconds = wall;
    info.speedKmh = caseJson["operation"].toObject()["speed_kmh"].toDouble();
    info.pantographs = caseJson["train"].toArray().size();
    QStringList line;
    for (const auto& cat : caseJson["catenaries"].toArray())
        line << cat.toObject()["name"].toString();
    info.line = line.join(" + ");
    info.caseJson = caseJson;
    return info;
}

}  // namespace

std::optional<QList<Catalogue::ResultInfo>> Catalogue::listResults(QString* error) {
    QSqlQuery q(m_db);
    if (!q.exec("SELECT r.id, c.name, r.created_at, r.wall_s, json_extract(r.settings, '$.case') "
                "FROM results r JOIN cases c ON c.id = r.case_id ORDER BY r.id DESC")) {
        sql::fail(error, QObject::tr("The stored results cannot be listed: the catalogue %1 "
                                     "cannot be read.")
                             .arg(m_path));
        return std::nullopt;
    }
    QList<ResultInfo> out;
    while (q.next())
        out << infoFrom(q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(),
                        q.value(3).toDouble(),
                        QJsonDocument::fromJson(q.value(4).toString().toUtf8()).object());
    return out;
}

std::optional<Catalogue::StoredResult> Catalogue::loadResult(qint64 id, QString* error) {
    QSqlQuery q(m_db);
    q.prepare(
        "SELECT c.name, r.created_at, r.wall_s, r.settings, r.time_series FROM results r "
        "JOIN cases c ON c.id = r.case_id WHERE r.id = ?");
    q.addBindValue(id);
    if (!q.exec() || !q.next()) {
        sql::fail(error, QObject::tr("Stored result %1 is not in the catalogue.").arg(id));
        return std::nullopt;
    }
    const QString caseName = q.value(0).toString();
    const QJsonObject settings = QJsonDocument::fromJson(q.value(3).toString().toUtf8()).object();
    const auto damaged = [&] {
        sql::fail(error, QObject::tr("The stored result %1 of case \"%2\" is damaged and cannot be "
                                     "shown; run the case again.")
                             .arg(id)
                             .arg(caseName));
        return std::nullopt;
    };
    const CaseReadResult read = caseFromJson(settings["case"].toObject());
    if (!read.ok())
        return damaged();
    const QByteArray raw = qUncompress(q.value(4).toByteArray());
    const int rows = settings["rows"].toInt();
    const QJsonArray cols = settings["columns"].toArray();
    const qsizetype columnBytes =
        static_cast<qsizetype>(rows) * cols.size() * static_cast<qsizetype>(sizeof(float));
    if (rows < 2 || raw.size() < columnBytes)
        return damaged();
    QMap<QString, QVector<float>> series;
    const float* f = reinterpret_cast<const float*>(raw.constData());
    for (int c = 0; c < cols.size(); ++c)
        series[cols[c].toString()] = QVector<float>(f + c * rows, f + (c + 1) * rows);
    auto r = resultFromSeries(read.simulationCase, series);
    if (!r)
        return damaged();
    r->wallSeconds = q.value(2).toDouble();
    if (settings.contains("snapshots") &&
        !unpackSnapshots(raw.mid(columnBytes), settings["snapshots"].toObject(), *r))
        return damaged();
    StoredResult out;
    out.info = infoFrom(id, caseName, q.value(1).toString(), q.value(2).toDouble(),
                        settings["case"].toObject());
    out.simulationCase = read.simulationCase;
    out.result = std::make_shared<const dynamics::SimulationResult>(std::move(*r));
    return out;
}

QString Catalogue::errorInWords(const QSqlError& error) {
    return sql::describe(error);
}

QString Catalogue::sqliteVersion() {
    QSqlQuery q(m_db);
    return q.exec("SELECT sqlite_version()") && q.next() ? q.value(0).toString() : QString();
}

std::optional<Catalogue::StoredResult> Catalogue::loadLatestResult(const QString& caseName,
                                                                   QString* error) {
    QSqlQuery q(m_db);
    q.prepare(
        "SELECT r.id FROM results r JOIN cases c ON c.id = r.case_id WHERE c.name = ? "
        "ORDER BY r.id DESC LIMIT 1");
    q.addBindValue(caseName);
    if (!q.exec() || !q.next()) {
        sql::fail(error, QObject::tr("Case \"%1\" has no stored result.").arg(caseName));
        return std::nullopt;
    }
    return loadResult(q.value(0).toLongLong(), error);
}

}  // namespace catenaria::db
