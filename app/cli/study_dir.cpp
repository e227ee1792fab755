#include "cli/study_dir.hpp"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSysInfo>
#include <cstdio>

#include "catenaria/version.hpp"
#include "cli/case_loading.hpp"
#include "db/result_export.hpp"
#include "db/study_runs.hpp"
#include "dynamics/simulation.hpp"
#include "dynamics/time_integrator.hpp"
#include "model/validation.hpp"
#include "study/geometry_deviations.hpp"
#include "study/study_plan.hpp"

namespace catenaria::cli {
namespace {

const char* kFolderFormat = "catenaria-study-folder";

bool sameFileContent(const QString& path, const QByteArray& content) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) && f.readAll() == content;
}

}  // namespace

QString runDir(const QString& dir, int index) {
    return QDir(dir).filePath(QStringLiteral("runs/%1").arg(index, 4, 10, QChar('0')));
}

QString runFile(const QString& dir, int index, const char* name) {
    return QDir(runDir(dir, index)).filePath(QString::fromLatin1(name));
}

PreparedStudy prepareStudy(const std::string& nameOrPath, const QString& dir,
                           const std::string& dbPath) {
    const QString arg = QString::fromStdString(nameOrPath);
    const QString path = db::resolveStudyFile(arg);
    if (path.isEmpty())
        throw InputError("study: \"" + nameOrPath +
                         "\" is neither a study file nor a bundled study (" +
                         db::bundledStudyNames().join(", ").toStdString() + ").");
    const db::StudyReadResult sr = db::readStudyFile(path);
    if (!sr.ok())
        throw InputError(sr.errors.join("\n").toStdString());
    const study::StudyDefinition& d = sr.definition;
    SimulationCase base;
    try {
        base = loadCase(d.baseCase, dbPath);
    } catch (const InputError& e) {
        std::string m = e.what();
        if (m.rfind("--case: ", 0) == 0)
            m = m.substr(8);
        throw InputError("study: base_case: " + m);
    }
    const QJsonObject canonical = db::canonicalCaseJson(base);
    const QStringList pathErrors =
        db::checkStudyPaths(sr, canonical, QString::fromStdString(base.name));
    if (!pathErrors.isEmpty())
        throw InputError(pathErrors.join("\n").toStdString());
    QStringList paths;
    for (const auto& p : d.parameters)
        paths.append(QString::fromStdString(p.path));

    const QJsonObject studyJson = db::readJsonObject(path);
    QJsonObject input{{"format", kFolderFormat},
                      {"format_version", 1},
                      {"software", QString("Catenaria ") + kVersionString},
                      {"name", QString::fromStdString(d.name)},
                      {"study", studyJson},
                      {"base_case", canonical},
                      {"runs", study::runCount(d)},
                      {"points", study::pointCount(d)},
                      {"samples", d.samples},
                      {"pantographs", static_cast<int>(base.train.size())},
                      {"parameters", QJsonArray::fromStringList(paths)}};
    QDir().mkpath(dir);
    const QString inPath = QDir(dir).filePath("study.in.json");
    if (QFile::exists(inPath)) {
        const QJsonObject old = db::readJsonObject(inPath);
        if (old.value("study") != input.value("study") ||
            old.value("base_case") != input.value("base_case"))
            throw InputError("--out: " + dir.toStdString() +
                             " holds the results of another study (or of another version of "
                             "this one); give another --out folder or remove it.");
    }
    QString error;
    const int runs = study::runCount(d);
    for (int point = 0; point < study::pointCount(d); ++point) {
        const auto values = study::pointValues(d, point);
        for (int sample = 0; sample < d.samples; ++sample) {
            const int index = point * d.samples + sample;
            study::RealizedDeviations realized;
            const auto rc = db::studyRunCase(sr, canonical, index, &error, &realized);
            QDir().mkpath(runDir(dir, index));
            if (!rc) {
                // A run whose case is refused is a failed run of the study, with its reason
                // (the other runs go on): written now, kept by study-task.
                const QJsonObject refused{
                    {"index", index}, {"status", "failed"}, {"refused", true}, {"error", error}};
                const QString resultPath = runFile(dir, index, "result.json");
                if (db::readJsonObject(resultPath) != refused &&
                    !db::writeJsonAtomically(resultPath, refused, &error))
                    throw InputError(error.toStdString());
                QFile::remove(runFile(dir, index, "case.json"));
            }
            const QJsonObject cj = rc ? db::caseToJson(*rc) : QJsonObject();
            const QByteArray content = QJsonDocument(cj).toJson(QJsonDocument::Indented);
            const QString casePath = runFile(dir, index, "case.json");
            if (rc && !sameFileContent(casePath, content) &&
                !db::writeJsonAtomically(casePath, cj, &error))
                throw InputError(error.toStdString());
            QJsonArray jv;
            for (double v : values)
                jv.append(v);
            const QJsonObject meta{
                {"index", index},
                {"point", point},
                {"sample", sample},
                {"values", jv},
                {"deviations", QJsonObject{{"dropper_height_rms_m", realized.dropperHeightRms},
                                           {"dropper_position_rms_m", realized.dropperPositionRms},
                                           {"support_height_rms_m", realized.supportHeightRms},
                                           {"irregularity_rms_m", realized.irregularityRms}}}};
            const QString metaPath = runFile(dir, index, "run.json");
            if (!sameFileContent(metaPath, QJsonDocument(meta).toJson(QJsonDocument::Indented)) &&
                !db::writeJsonAtomically(metaPath, meta, &error))
                throw InputError(error.toStdString());
        }
    }
    if (!QFile::exists(inPath) && !db::writeJsonAtomically(inPath, input, &error))
        throw InputError(error.toStdString());
    PreparedStudy s;
    s.dir = dir;
    s.input = input;
    s.runs = runs;
    s.pantographs = static_cast<int>(base.train.size());
    s.samples = d.samples;
    s.parameterPaths = paths;
    s.name = QString::fromStdString(d.name);
    return s;
}

PreparedStudy openPreparedStudy(const QString& dir) {
    QString error;
    const QJsonObject in = db::readJsonObject(QDir(dir).filePath("study.in.json"), &error);
    if (in.value("format").toString() != kFolderFormat)
        throw InputError(dir.toStdString() +
                         " holds no prepared study (no study.in.json); run `catenaria-cli study "
                         "FILE --out " +
                         dir.toStdString() + "` first.");
    PreparedStudy s;
    s.dir = dir;
    s.input = in;
    s.runs = in.value("runs").toInt();
    s.pantographs = in.value("pantographs").toInt(1);
    s.samples = in.value("samples").toInt(1);
    for (const auto& v : in.value("parameters").toArray())
        s.parameterPaths.append(v.toString());
    s.name = in.value("name").toString();
    return s;
}

bool runComplete(const QString& dir, int index) {
    const QJsonObject r = db::readJsonObject(runFile(dir, index, "result.json"));
    return r.value("status").toString() == "done" && r.value("index").toInt(-1) == index;
}

std::vector<int> pendingRuns(const PreparedStudy& s) {
    std::vector<int> out;
    for (int i = 0; i < s.runs; ++i)
        if (!runComplete(s.dir, i))
            out.push_back(i);
    return out;
}

int runStudyTask(const QString& dir, int index) {
    const PreparedStudy s = openPreparedStudy(dir);
    if (index < 0 || index >= s.runs)
        throw InputError("study-task: --index " + std::to_string(index) + " is outside 0…" +
                         std::to_string(s.runs - 1) + " (the study has " + std::to_string(s.runs) +
                         " runs).");
    const QString resultPath = runFile(dir, index, "result.json");
    if (runComplete(dir, index)) {
        std::printf("run %d: already complete\n", index);
        return kExitOk;
    }
    const qint64 started = QDateTime::currentMSecsSinceEpoch();
    QElapsedTimer wall;
    wall.start();
    QJsonObject result{{"index", index},
                       {"host", QSysInfo::machineHostName()},
                       {"started_ms", static_cast<double>(started)}};
    QString error;
    auto fail = [&](const QString& why, int code) {
        result["status"] = "failed";
        result["error"] = why;
        result["finished_ms"] = static_cast<double>(QDateTime::currentMSecsSinceEpoch());
        db::writeJsonAtomically(resultPath, result, &error);
        std::fprintf(stderr, "run %d failed: %s\n", index, qPrintable(why));
        return code;
    };
    if (const QJsonObject old = db::readJsonObject(resultPath); old.value("refused").toBool()) {
        std::fprintf(stderr, "run %d failed: %s\n", index,
                     qPrintable(old.value("error").toString()));
        return kExitBadInput;
    }
    const auto cr = db::readCaseFile(runFile(dir, index, "case.json"));
    if (!cr.ok())
        return fail(cr.errors.join(" "), kExitBadInput);
    const SimulationCase& c = cr.simulationCase;
    dynamics::setTimedFactorChoice(false);  // the same result bit for bit on every engine
    dynamics::SimulationResult r;
    try {
        r = dynamics::runSimulation(c);
    } catch (const InputError& e) {
        return fail(QString::fromUtf8(e.what()), kExitBadInput);
    } catch (const std::exception& e) {
        return fail(QString::fromUtf8(e.what()), kExitRunFailed);
    }
    const QJsonObject statistics = db::studyRunStatistics(c, r);
    result["status"] = "done";
    result["solver_s"] = r.wallSeconds;
    result["statics_s"] = r.staticsSeconds;
    result["task_wall_s"] = wall.nsecsElapsed() * 1e-9;
    result["finished_ms"] = static_cast<double>(QDateTime::currentMSecsSinceEpoch());
    result["steps"] = static_cast<double>(r.steps);
    result["dofs"] = r.dofs;
    result["pantographs"] = statistics["pantographs"];
    result["uplift_mm"] = statistics["uplift_mm"];
    result["static_slack_droppers"] = statistics["static_slack_droppers"];
    result["largest_static_slack_mm"] = statistics["largest_static_slack_mm"];
    result["summary"] = db::summaryJson(c, r);
    if (!db::writeJsonAtomically(resultPath, result, &error)) {
        std::fprintf(stderr, "run %d: %s\n", index, qPrintable(error));
        return kExitRunFailed;
    }
    std::printf("run %d: done, solver %.2f s\n", index, r.wallSeconds);
    return kExitOk;
}

}  // namespace catenaria::cli
