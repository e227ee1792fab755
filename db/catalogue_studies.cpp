// The studies of a catalogue (issue 15, item 4): Catalogue::saveStudy, studyNames, loadStudy.
// A study and its runs are written in one transaction, so a reader sees the whole study or
// none of it.
#include <QJsonArray>
#include <QJsonDocument>

#include "catenaria/version.hpp"
#include "db/catalogue.hpp"
#include "db/sql_support.hpp"

namespace catenaria::db {
namespace {

using sql::DbError;
using sql::exec;
using sql::scalar;
using sql::Transaction;

}  // namespace

bool Catalogue::saveStudy(const StoredStudy& study, QString* error) {
    if (study.name.trimmed().isEmpty())
        return sql::fail(error, QObject::tr("the study was not stored: it has no name."));
    try {
        Transaction t(m_db);
        const QVariant caseId =
            scalar(m_db, "SELECT id FROM cases WHERE name = ?", {study.baseCase});
        if (!caseId.isValid())
            throw DbError{QObject::tr("there is no case \"%1\" to store study \"%2\" with; save "
                                      "the case first.")
                              .arg(study.baseCase, study.name)};
        exec(m_db, "DELETE FROM studies WHERE name = ?", {study.name});
        exec(m_db,
             "INSERT INTO studies (name, case_id, definition, solver_version, base_case_json) "
             "VALUES (?, ?, ?, ?, ?)",
             {study.name, caseId, sql::compactJson(study.definition), QString(kVersionString),
              study.baseCaseSnapshot.isEmpty()
                  ? QVariant()
                  : QVariant(sql::compactJson(study.baseCaseSnapshot))});
        const QVariant studyId = scalar(m_db, "SELECT last_insert_rowid()");
        for (const StudyRun& r : study.runs) {
            QJsonArray values;
            for (double v : r.values)
                values.append(v);
            exec(m_db,
                 "INSERT INTO study_runs (study_id, run_index, parameter_values, run_case, "
                 "statistics, solver_s) VALUES (?, ?, ?, ?, ?, ?)",
                 {studyId, r.index, sql::compactJson(values), sql::compactJson(r.runCase),
                  sql::compactJson(r.done() ? r.statistics : QJsonObject{{"failed", r.error}}),
                  r.done() ? r.solverSeconds : 0.0});
        }
        t.commit();
    } catch (const DbError& e) {
        return sql::fail(error, QObject::tr("the study was not stored: %1").arg(e.message));
    }
    return true;
}

QStringList Catalogue::studyNames(const QString& baseCase) {
    QStringList out;
    try {
        QSqlQuery q = baseCase.isEmpty()
                          ? exec(m_db, "SELECT name FROM studies ORDER BY id DESC")
                          : exec(m_db,
                                 "SELECT s.name FROM studies s JOIN cases c ON c.id = s.case_id "
                                 "WHERE c.name = ? ORDER BY s.id DESC",
                                 {baseCase});
        while (q.next())
            out << q.value(0).toString();
    } catch (const DbError&) {
    }
    return out;
}

std::optional<Catalogue::StoredStudy> Catalogue::loadStudy(const QString& name, QString* error) {
    try {
        QSqlQuery q = exec(m_db,
                           "SELECT s.id, c.name, s.definition, s.created_at, s.base_case_json FROM "
                           "studies s JOIN "
                           "cases c ON c.id = s.case_id WHERE s.name = ?",
                           {name});
        if (!q.next()) {
            sql::fail(error, QObject::tr("there is no study \"%1\" in the catalogue.").arg(name));
            return std::nullopt;
        }
        StoredStudy s;
        s.name = name;
        s.baseCase = q.value(1).toString();
        s.definition = QJsonDocument::fromJson(q.value(2).toString().toUtf8()).object();
        s.createdAt = QDateTime::fromString(q.value(3).toString(), Qt::ISODate);
        s.createdAt.setTimeSpec(Qt::UTC);
        if (!q.value(4).isNull())
            s.baseCaseSnapshot = QJsonDocument::fromJson(q.value(4).toString().toUtf8()).object();
        QSqlQuery r = exec(m_db,
                           "SELECT run_index, parameter_values, run_case, statistics, solver_s "
                           "FROM study_runs WHERE study_id = ? ORDER BY run_index",
                           {q.value(0)});
        while (r.next()) {
            StudyRun run;
            run.index = r.value(0).toInt();
            for (const auto& v : QJsonDocument::fromJson(r.value(1).toString().toUtf8()).array())
                run.values.push_back(v.toDouble());
            run.runCase = QJsonDocument::fromJson(r.value(2).toString().toUtf8()).object();
            run.statistics = QJsonDocument::fromJson(r.value(3).toString().toUtf8()).object();
            run.solverSeconds = r.value(4).toDouble();
            if (run.statistics.contains("failed")) {
                run.error = run.statistics.value("failed").toString();
                run.statistics = {};
            }
            s.runs.push_back(std::move(run));
        }
        return s;
    } catch (const DbError& e) {
        sql::fail(error, e.message);
        return std::nullopt;
    }
}

}  // namespace catenaria::db
