// The collect step of a study: merges the runs' results into study.csv and study.json and draws
// the charts (each statistic against the first swept parameter with the criteria, Monte Carlo
// histograms). Run by the local engine when its runs are done and by the Slurm collect job.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QTextStream>
#include <algorithm>
#include <cmath>
#include <map>

#include "cli/study_dir.hpp"
#include "db/study_runs.hpp"
#include "study/study_plan.hpp"
#include "study/study_statistics.hpp"
#include "ui/study/study_limits.hpp"
#include "ui/study/study_plots.hpp"

namespace catenaria::cli {
namespace {

using ui::parameterLabel;
using ui::statisticLimits;

QString exact(double v) {
    return std::isfinite(v) ? QString::number(v, 'g', 17) : QString();
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
QString csvField(QString v) {
    v.replace('\n', ' ');
    if (!v.contains(',') && !v.contains('"'))
        return v;
    return '"' + v.replace('"', "\"\"") + '"';
}

struct Row {
    int index = 0, point = 0, sample = 0;
    std::vector<double> values;
    bool done = false;
    QString error;
    double solver = 0.0, speedKmh = 0.0;
    int slackDroppers = 0;      // as built: droppers slack in the static state
    double largestSlack = 0.0;  // mm
    double started = 0.0, finished = 0.0;
    // [pantograph][statistic key]
    std::vector<std::map<std::string, double>> stats;
    QJsonObject statistics;  // as db::studyRunStatistics stored it
};

double statOf(const Row& r, int pantograph, study::Statistic s) {
    if (!r.done || pantograph >= static_cast<int>(r.stats.size()))
        return std::nan("");
    const auto it = r.stats[static_cast<std::size_t>(pantograph)].find(study::statisticKey(s));
    return it == r.stats[static_cast<std::size_t>(pantograph)].end() ? std::nan("") : it->second;
}

QString statLabel(study::Statistic s) {
    switch (s) {
        case study::Statistic::Mean:
            return QObject::tr("Mean contact force Fm (N)");
        case study::Statistic::Sigma:
            return QObject::tr("Standard deviation σ (N)");
        case study::Statistic::StatMax:
            return QObject::tr("Statistical maximum Fm + 3σ (N)");
        case study::Statistic::StatMin:
            return QObject::tr("Statistical minimum Fm − 3σ (N)");
        case study::Statistic::Max:
            return QObject::tr("Largest contact force (N)");
        case study::Statistic::Min:
            return QObject::tr("Smallest contact force (N)");
        case study::Statistic::LossPercent:
            return QObject::tr("Contact loss (%)");
        case study::Statistic::UpliftMm:
            return QObject::tr("Largest uplift at the supports (mm)");
    }
    return {};
}

}  // namespace

bool collectStudy(const PreparedStudy& s, QString* error, QString* summary) {
    const db::StudyReadResult sr = db::studyFromJson(s.input.value("study").toObject());
    if (!sr.ok()) {
        *error = sr.errors.join(" ");
        return false;
    }
    const auto& def = sr.definition;
    std::vector<Row> rows;
    for (int i = 0; i < s.runs; ++i) {
        Row r;
        r.index = i;
        const QJsonObject meta = db::readJsonObject(runFile(s.dir, i, "run.json"));
        r.point = meta.value("point").toInt(i / std::max(1, s.samples));
        r.sample = meta.value("sample").toInt(i % std::max(1, s.samples));
        for (const auto& v : meta.value("values").toArray())
            r.values.push_back(v.toDouble());
        const QJsonObject res = db::readJsonObject(runFile(s.dir, i, "result.json"));
        r.done = res.value("status").toString() == "done";
        r.error = res.value("error").toString();
        r.solver = res.value("solver_s").toDouble();
        r.slackDroppers = res.value("static_slack_droppers").toInt();
        r.largestSlack = res.value("largest_static_slack_mm").toDouble();
        r.started = res.value("started_ms").toDouble();
        r.finished = res.value("finished_ms").toDouble();
        r.speedKmh = res.value("summary").toObject().value("speed_kmh").toDouble();
        r.statistics = QJsonObject{{"pantographs", res.value("pantographs")},
                                   {"uplift_mm", res.value("uplift_mm")}};
        for (const auto& p : res.value("pantographs").toArray()) {
            std::map<std::string, double> m;
            const QJsonObject o = p.toObject();
            for (auto it = o.begin(); it != o.end(); ++it)
                m[it.key().toStdString()] = it.value().toDouble();
            m[study::statisticKey(study::Statistic::UpliftMm)] = res.value("uplift_mm").toDouble();
            r.stats.push_back(m);
        }
        rows.push_back(r);
    }
    const int pantographs = std::max(1, s.pantographs);

    // study.csv: one row per run; the solver time last so that the columns before it are the
    // same bit for bit whatever the engine.
    QSaveFile csv(QDir(s.dir).filePath("study.csv"));
    if (!csv.open(QIODevice::WriteOnly)) {
        *error = QObject::tr("%1: cannot be written.").arg(csv.fileName());
        return false;
    }
    {
        QTextStream out(&csv);
        out << "run,point,sample";
        for (const QString& p : s.parameterPaths)
            out << ',' << p;
        out << ",status";
        for (int p = 0; p < pantographs; ++p)
            for (auto st : def.statistics)
                if (!study::isLineWide(st))
                    out << ",p" << p + 1 << '_' << QString::fromStdString(study::statisticKey(st));
        for (auto st : def.statistics)
            if (study::isLineWide(st))
                out << ',' << QString::fromStdString(study::statisticKey(st));
        out << ",static_slack_droppers,largest_static_slack_mm,reason,solver_s\n";
        for (const Row& r : rows) {
            out << r.index << ',' << r.point << ',' << r.sample;
            for (double v : r.values)
                out << ',' << exact(v);
            out << ',' << (r.done ? "done" : (r.error.isEmpty() ? "pending" : "failed"));
            for (int p = 0; p < pantographs; ++p)
                for (auto st : def.statistics)
                    if (!study::isLineWide(st))
                        out << ',' << exact(statOf(r, p, st));
            for (auto st : def.statistics)
                if (study::isLineWide(st))
                    out << ',' << exact(statOf(r, 0, st));
            if (r.done)
                out << ',' << r.slackDroppers << ',' << exact(r.largestSlack);
            else
                out << ",,";
            out << ',' << (r.done ? QString() : csvField(r.error));
            out << ',' << (r.done ? exact(r.solver) : QString()) << '\n';
        }
    }
    if (!csv.commit()) {
        *error = QObject::tr("%1: cannot be written.").arg(csv.fileName());
        return false;
    }

    // Timings: the local engine's measured wall time, else (Slurm) the span of the tasks.
    int done = 0, failed = 0;
    double solverSum = 0.0, first = 1e300, last = -1e300;
    for (const Row& r : rows) {
        if (r.done) {
            ++done;
            solverSum += r.solver;
            first = std::min(first, r.started);
            last = std::max(last, r.finished);
        } else if (!r.error.isEmpty()) {
            ++failed;
        }
    }
    std::vector<db::StudyRunRecord> records;
    for (const Row& r : rows)
        records.push_back({r.index, r.done, r.done ? QString() : r.error, r.statistics});
    db::StudyAccount account = db::accountStudy(records, pantographs);
    account.firstRunNumber = 0;  // as runs/NNNN and study.csv number them
    const QString accountText = db::accountSentence(account);
    QJsonObject engine = db::readJsonObject(QDir(s.dir).filePath("engine.json"));
    if (engine.isEmpty())
        engine = QJsonObject{{"engine", "slurm"},
                             {"wall_s", done ? (last - first) * 1e-3 : 0.0},
                             {"wall_s_basis", "first task start to last task end"},
                             {"solver_s_sum", solverSum},
                             {"runs_executed", done}};
    const double wall = engine.value("wall_s").toDouble();
    const double passSolver = engine.value("solver_s_sum").toDouble();

    // Points: percentiles over the samples.
    const int points = s.runs / std::max(1, s.samples);
    QJsonArray jpoints;
    for (int pt = 0; pt < points; ++pt) {
        QJsonArray jv;
        for (double v : rows[static_cast<std::size_t>(pt * s.samples)].values)
            jv.append(v);
        QJsonArray jp;
        for (int p = 0; p < pantographs; ++p) {
            QJsonObject stats;
            for (auto st : def.statistics) {
                std::vector<double> v;
                for (int k = 0; k < s.samples; ++k) {
                    const double x =
                        statOf(rows[static_cast<std::size_t>(pt * s.samples + k)], p, st);
                    if (std::isfinite(x))
                        v.push_back(x);
                }
                QJsonObject o{{"samples", static_cast<int>(v.size())}};
                if (!v.empty()) {
                    double mean = 0, sq = 0;
                    for (double x : v)
                        mean += x;
                    mean /= v.size();
                    for (double x : v)
                        sq += (x - mean) * (x - mean);
                    o["mean"] = mean;
                    o["std"] = v.size() > 1 ? std::sqrt(sq / (v.size() - 1)) : 0.0;
                    o["min"] = *std::min_element(v.begin(), v.end());
                    o["p5"] = study::percentile(v, 5);
                    o["median"] = study::percentile(v, 50);
                    o["p95"] = study::percentile(v, 95);
                    o["max"] = *std::max_element(v.begin(), v.end());
                }
                stats[QString::fromStdString(study::statisticKey(st))] = o;
            }
            jp.append(QJsonObject{{"pantograph", p + 1}, {"statistics", stats}});
        }
        int pointDone = 0, pointFailed = 0;
        for (int k = 0; k < s.samples; ++k) {
            const Row& r = rows[static_cast<std::size_t>(pt * s.samples + k)];
            pointDone += r.done ? 1 : 0;
            pointFailed += !r.done && !r.error.isEmpty() ? 1 : 0;
        }
        jpoints.append(
            QJsonObject{{"point", pt},
                        {"values", jv},
                        {"samples_done", pointDone},
                        {"samples_failed", pointFailed},
                        {"speed_kmh", rows[static_cast<std::size_t>(pt * s.samples)].speedKmh},
                        {"pantographs", jp}});
    }
    QJsonArray jrows;
    for (const Row& r : rows) {
        QJsonArray jv;
        for (double v : r.values)
            jv.append(v);
        QJsonObject o{{"run", r.index},
                      {"point", r.point},
                      {"sample", r.sample},
                      {"values", jv},
                      {"status", r.done ? "done" : (r.error.isEmpty() ? "pending" : "failed")}};
        if (!r.error.isEmpty() && !r.done)
            o["error"] = r.error;
        if (r.done) {
            o["solver_s"] = r.solver;
            o["static_slack_droppers"] = r.slackDroppers;
            o["largest_static_slack_mm"] = r.largestSlack;
            QJsonArray jp;
            for (int p = 0; p < pantographs; ++p) {
                QJsonObject so;
                for (auto st : def.statistics)
                    so[QString::fromStdString(study::statisticKey(st))] = statOf(r, p, st);
                jp.append(so);
            }
            o["pantographs"] = jp;
        }
        jrows.append(o);
    }
    QJsonObject table{{"study", s.name},
                      {"description", QString::fromStdString(def.description)},
                      {"parameters", QJsonArray::fromStringList(s.parameterPaths)},
                      {"samples", s.samples},
                      {"seed", static_cast<double>(def.seed)},
                      {"runs", s.runs},
                      {"runs_done", done},
                      {"runs_failed", failed},
                      {"engine", engine},
                      {"wall_s", wall},
                      {"solver_s_sum", passSolver},
                      {"wall_over_solver_sum", passSolver > 0 ? wall / passSolver : 0.0},
                      {"solver_s_sum_all_runs", solverSum},
                      {"points", jpoints},
                      {"rows", jrows}};
    // n of N runs done, k failed, which failed and why, and the governing pantograph.
    const QJsonObject aj = db::accountJson(account);
    for (auto it = aj.begin(); it != aj.end(); ++it)
        table[it.key()] = it.value();
    table["percentiles_of"] = QObject::tr("the %1 runs done").arg(done);
    if (!db::writeJsonAtomically(QDir(s.dir).filePath("study.json"), table, error))
        return false;

    // Charts.
    const QString plots = QDir(s.dir).filePath("plots");
    QDir().mkpath(plots);
    auto pointSpeed = [&](int pt) {
        return rows[static_cast<std::size_t>(pt * s.samples)].speedKmh;
    };
    for (int p = 0; p < pantographs; ++p) {
        const QString suffix = pantographs > 1 ? QStringLiteral("_p%1").arg(p + 1) : QString();
        const QString who = pantographs > 1 ? QObject::tr(", pantograph %1").arg(p + 1) : QString();
        for (auto st : def.statistics) {
            if (study::isLineWide(st) && p > 0)
                continue;
            const QString key = QString::fromStdString(study::statisticKey(st));
            // Per point: the values of its samples.
            std::vector<std::vector<double>> perPoint(static_cast<std::size_t>(points));
            std::vector<double> medianMean(static_cast<std::size_t>(points));
            for (int pt = 0; pt < points; ++pt) {
                std::vector<double> means;
                for (int k = 0; k < s.samples; ++k) {
                    const Row& r = rows[static_cast<std::size_t>(pt * s.samples + k)];
                    const double x = statOf(r, p, st);
                    if (std::isfinite(x))
                        perPoint[static_cast<std::size_t>(pt)].push_back(x);
                    const double m = statOf(r, p, study::Statistic::Mean);
                    if (std::isfinite(m))
                        means.push_back(m);
                }
                medianMean[static_cast<std::size_t>(pt)] = study::percentile(means, 50);
            }
            if (!s.parameterPaths.isEmpty()) {
                ui::StudyChart chart;
                chart.title = statLabel(st) + who + " — " + accountText;
                chart.xLabel = parameterLabel(s.parameterPaths.front());
                chart.yLabel = statLabel(st);
                // One series per combination of the other parameters.
                std::map<std::vector<double>, ui::StudySeries> groups;
                std::vector<double> lx, lspeed, lmean;
                for (int pt = 0; pt < points; ++pt) {
                    const auto& v = rows[static_cast<std::size_t>(pt * s.samples)].values;
                    std::vector<double> rest(v.begin() + 1, v.end());
                    auto& g = groups[rest];
                    if (g.x.empty()) {
                        QStringList parts;
                        for (int i = 1; i < s.parameterPaths.size(); ++i)
                            parts.append(QStringLiteral("%1 = %2")
                                             .arg(parameterLabel(s.parameterPaths[i]))
                                             .arg(v[static_cast<std::size_t>(i)]));
                        g.label = parts.join(", ");
                    }
                    g.x.push_back(v.front());
                    g.values.push_back(perPoint[static_cast<std::size_t>(pt)]);
                    if (groups.size() == 1) {
                        lx.push_back(v.front());
                        lspeed.push_back(pointSpeed(pt));
                        lmean.push_back(medianMean[static_cast<std::size_t>(pt)]);
                    }
                }
                for (auto& [k, g] : groups)
                    chart.series.push_back(g);
                for (const Row& r : rows)
                    if (!r.done && !r.error.isEmpty() && !r.values.empty())
                        chart.failedX.push_back(r.values.front());
                chart.failedLabel = QObject::tr("failed run");
                chart.limits = statisticLimits(st, lx, lspeed, lmean);
                if (!ui::saveStudyChart(chart, QDir(plots).filePath(key + suffix + ".png"), 1000,
                                        600, error))
                    return false;
            }
            if (s.samples > 1 && points <= 8)
                for (int pt = 0; pt < points; ++pt) {
                    ui::StudyHistogram h;
                    const auto& v = rows[static_cast<std::size_t>(pt * s.samples)].values;
                    QStringList parts;
                    for (int i = 0; i < s.parameterPaths.size(); ++i)
                        parts.append(QStringLiteral("%1 = %2")
                                         .arg(parameterLabel(s.parameterPaths[i]))
                                         .arg(v[static_cast<std::size_t>(i)]));
                    h.title = statLabel(st) + who +
                              (parts.isEmpty() ? QString()
                                               : QStringLiteral(" (") + parts.join(", ") + ")") +
                              " — " +
                              QObject::tr("%1 of %2 samples done")
                                  .arg(perPoint[static_cast<std::size_t>(pt)].size())
                                  .arg(s.samples);
                    h.xLabel = statLabel(st);
                    h.values = perPoint[static_cast<std::size_t>(pt)];
                    const double sp = pointSpeed(pt);
                    for (auto& l : statisticLimits(st, {0.0}, {sp},
                                                   {medianMean[static_cast<std::size_t>(pt)]}))
                        h.limits.push_back(l);
                    const QString name =
                        points > 1
                            ? QStringLiteral("hist_%1%2_point%3.png").arg(key, suffix).arg(pt + 1)
                            : QStringLiteral("hist_%1%2.png").arg(key, suffix);
                    if (!ui::saveStudyHistogram(h, QDir(plots).filePath(name), 900, 550, error))
                        return false;
                }
        }
    }

    // The summary printed by the command: n of N runs done, k failed (and why), the governing
    // pantograph, then per point and pantograph the median (and 5–95 %) of each statistic over
    // the runs done.
    if (summary) {
        QString t;
        QTextStream o(&t);
        o << QObject::tr("Study %1: %2").arg(s.name, accountText) << "\n";
        for (const QString& line : db::failureLines(account))
            o << "  " << QObject::tr("failed: %1").arg(line) << "\n";
        if (account.governing >= 0)
            o << "  " << db::governingSentence(account) << "\n";
        for (int pt = 0; pt < points; ++pt) {
            const QJsonObject jpt = jpoints[pt].toObject();
            QStringList head;
            for (int i = 0; i < s.parameterPaths.size(); ++i)
                head.append(QStringLiteral("%1 = %2")
                                .arg(s.parameterPaths[i])
                                .arg(jpt.value("values").toArray()[i].toDouble()));
            const QString where = head.isEmpty() ? QObject::tr("base case") : head.join(", ");
            const QJsonArray jp = jpt.value("pantographs").toArray();
            for (int p = 0; p < static_cast<int>(jp.size()); ++p) {
                o << "  " << where;
                if (pantographs > 1)
                    o << QObject::tr(", pantograph %1").arg(p + 1);
                o << ":";
                const QJsonObject stats = jp[p].toObject().value("statistics").toObject();
                for (auto st : def.statistics) {
                    if (study::isLineWide(st) && p > 0)
                        continue;
                    const QJsonObject so =
                        stats.value(QString::fromStdString(study::statisticKey(st))).toObject();
                    if (!so.contains("median"))
                        continue;
                    o << ' ' << QString::fromStdString(study::statisticKey(st)) << ' '
                      << QString::number(so.value("median").toDouble(), 'f', 1);
                    if (s.samples > 1)
                        o << " [" << QString::number(so.value("p5").toDouble(), 'f', 1) << "…"
                          << QString::number(so.value("p95").toDouble(), 'f', 1) << "]";
                }
                if (jpt.value("samples_done").toInt() == 0)
                    o << ' ' << QObject::tr("no run done");
                o << "\n";
            }
        }
        if (s.samples > 1)
            o << QObject::tr(
                     "  (median [5–95 %] over %1 samples per point: percentiles of the runs "
                     "done)\n")
                     .arg(s.samples);
        *summary = t;
    }
    return true;
}

}  // namespace catenaria::cli
