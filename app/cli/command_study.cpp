// catenaria-cli study FILE|NAME --out DIR [--jobs N] [--engine local|slurm] [--json] [--report]
//                   [--allow-failures] [--db FILE]
//                   [--partition P] [--time T] [--mem M] [--account A] [--array-limit N]
// catenaria-cli study --status DIR [--json]
// catenaria-cli study-task DIR --index I      (one run; what the workers and Slurm tasks run)
// catenaria-cli study-collect DIR             (merges the table and draws the charts)
// Parameter sweeps and Monte Carlo studies of geometry deviations (docs/study-format.md).
// A study with failed runs says so ("n of N runs done, k failed", each failed run with its
// reason) and exits 1, unless --allow-failures (then 0: the statistics are of the runs done).
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QObject>
#include <cstdio>
#include <limits>
#include <thread>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "cli/study_dir.hpp"
#include "cli/study_engines.hpp"
#include "cli/study_report.hpp"
#include "db/safe_name.hpp"
#include "model/validation.hpp"

namespace catenaria::cli {
namespace {

int wholeNumber(const Args& a, const std::string& option, int min, int fallback) {
    if (!a.has(option))
        return fallback;
    return parseWholeNumber(a.option(option), option, min, std::numeric_limits<int>::max());
}

}  // namespace

int commandStudy(int argc, char** argv) {
    const Args a = parseArgs(argc, argv, 2, {"--json", "--report", "--allow-failures"},
                             {"--out", "--jobs", "--engine", "--db", "--status", "--partition",
                              "--time", "--mem", "--account", "--array-limit"});
    const bool json = a.flag("--json");
    if (a.has("--status")) {
        if (!a.positional.empty())
            throw UsageError("study --status DIR takes no study file");
        return printStudyStatus(QString::fromStdString(a.option("--status")), json);
    }
    if (a.positional.size() != 1)
        throw UsageError("study needs one study file or bundled study name");
    const std::string engine = a.option("--engine", "local");
    if (engine != "local" && engine != "slurm")
        throw UsageError("--engine must be local or slurm");
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const int jobs = wholeNumber(a, "--jobs", 1, cores);
    QElapsedTimer total;
    total.start();
    // The study name is known once read: the default folder is out/<name>.
    QString out = QString::fromStdString(a.option("--out"));
    if (out.isEmpty()) {
        const QString path = db::resolveStudyFile(QString::fromStdString(a.positional[0]));
        const auto sr =
            db::readStudyFile(path.isEmpty() ? QString::fromStdString(a.positional[0]) : path);
        out = QStringLiteral("out/") +
              db::safePathName(QString::fromStdString(sr.definition.name), QStringLiteral("study"));
    }
    const PreparedStudy s = prepareStudy(a.positional[0], out, a.option("--db"));
    if (engine == "slurm") {
        SlurmOptions o;
        o.partition = QString::fromStdString(a.option("--partition"));
        o.time = QString::fromStdString(a.option("--time"));
        o.mem = QString::fromStdString(a.option("--mem"));
        o.account = QString::fromStdString(a.option("--account"));
        o.arrayLimit = wholeNumber(a, "--array-limit", 1, 0);
        o.report = a.flag("--report");
        submitSlurm(s, o, json);
        return kExitOk;
    }
    for (const char* o : {"--partition", "--time", "--mem", "--account", "--array-limit"})
        if (a.has(o))
            throw UsageError(std::string(o) + " applies only to --engine slurm");
    const int failed = runLocalEngine(s, jobs, true);
    if (failed < 0)
        return kExitRunFailed;
    QString error, summary;
    if (!collectStudy(s, &error, &summary))
        throw RunError(error.toStdString());
    if (a.flag("--report") && writeStudyReport(s, summary, &error) < 0)
        throw RunError(error.toStdString());
    const QJsonObject table = db::readJsonObject(QDir(out).filePath("study.json"));
    if (json) {
        QJsonObject o = table;
        o.remove("rows");
        o["out"] = QDir(out).absolutePath();
        o["total_wall_s"] = total.nsecsElapsed() * 1e-9;
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Indented).constData());
    } else {
        std::fputs(qPrintable(summary), stdout);
        const QJsonObject e = table.value("engine").toObject();
        if (e.value("runs_executed").toInt() > 0)
            std::printf(
                "  wall %.2f s for %d runs on %d workers, solver time summed %.2f s: wall / "
                "sum = %.3f (load average before %s)\n",
                e.value("wall_s").toDouble(), e.value("runs_executed").toInt(),
                e.value("jobs").toInt(), e.value("solver_s_sum").toDouble(),
                table.value("wall_over_solver_sum").toDouble(),
                qPrintable(e.value("load_average_before").toString()));
        std::printf("Wrote %s: study.csv, study.json, plots/, runs/\n",
                    qPrintable(QDir(out).path()));
    }
    const int failedRuns = table.value("runs_failed").toInt();
    if (failedRuns > 0 && !json)
        std::fprintf(stderr, "%s\n",
                     qPrintable(a.flag("--allow-failures")
                                    ? QObject::tr("study: %n run(s) failed; their statistics are "
                                                  "missing (--allow-failures: exit 0).",
                                                  nullptr, failedRuns)
                                    : QObject::tr("study: %n run(s) failed; their statistics are "
                                                  "missing (exit 1; --allow-failures accepts a "
                                                  "study with failed runs).",
                                                  nullptr, failedRuns)));
    return failedRuns > 0 && !a.flag("--allow-failures") ? kExitRunFailed : kExitOk;
}

int commandStudyTask(int argc, char** argv) {
    const Args a = parseArgs(argc, argv, 2, {}, {"--index"});
    if (a.positional.size() != 1 || !a.has("--index"))
        throw UsageError("study-task needs the study folder and --index I");
    const int i =
        parseWholeNumber(a.option("--index"), "--index", 0, std::numeric_limits<int>::max());
    return runStudyTask(QString::fromStdString(a.positional[0]), i);
}

int commandStudyCollect(int argc, char** argv) {
    const Args a = parseArgs(argc, argv, 2, {"--report"}, {});
    if (a.positional.size() != 1)
        throw UsageError("study-collect needs the study folder");
    const PreparedStudy s = openPreparedStudy(QString::fromStdString(a.positional[0]));
    QString error, summary;
    if (!collectStudy(s, &error, &summary))
        throw RunError(error.toStdString());
    if (a.flag("--report") && writeStudyReport(s, summary, &error) < 0)
        throw RunError(error.toStdString());
    std::fputs(qPrintable(summary), stdout);
    return pendingRuns(s).empty() ? kExitOk : kExitRunFailed;
}

}  // namespace catenaria::cli
