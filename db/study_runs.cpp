#include "db/study_runs.hpp"

#include <QJsonArray>
#include <QObject>
#include <algorithm>
#include <cmath>
#include <limits>

#include "study/study_plan.hpp"
#include "study/study_statistics.hpp"

namespace catenaria::db {

QString describeStudyValues(const QStringList& paths, const std::vector<double>& values) {
    QStringList parts;
    for (int i = 0; i < paths.size() && i < static_cast<int>(values.size()); ++i)
        parts.append(
            QStringLiteral("%1 = %2").arg(paths[i]).arg(values[static_cast<std::size_t>(i)]));
    return parts.join(", ");
}

std::optional<SimulationCase> studyRunCase(const StudyReadResult& sr,
                                           const QJsonObject& canonicalBase, int index,
                                           QString* error, study::RealizedDeviations* realized) {
    const study::StudyDefinition& d = sr.definition;
    const study::RunSpec spec = study::runSpec(d, index);
    QStringList paths;
    for (const auto& p : d.parameters)
        paths.append(QString::fromStdString(p.path));
    const QString at = QStringLiteral("the run at %1").arg(describeStudyValues(paths, spec.values));
    QString e;
    const QJsonObject pj = pointCaseJson(sr, canonicalBase, spec.values, &e);
    if (pj.isEmpty()) {
        *error = at + ": " + e + ".";
        return std::nullopt;
    }
    const auto pr = caseFromJson(pj);
    if (!pr.ok()) {
        *error = at + ": " + pr.errors.join(" ");
        return std::nullopt;
    }
    SimulationCase rc = pr.simulationCase;
    study::RealizedDeviations r;
    if (d.deviations.any())
        rc = study::applyDeviations(pr.simulationCase, d.deviations, d.seed, spec.sample, &r);
    if (realized)
        *realized = r;
    // Studies keep no wire snapshots: only statistics are collected.
    rc.solver.snapshotRate = 0.0;
    rc.name = QStringLiteral("%1-run-%2")
                  .arg(QString::fromStdString(d.name))
                  .arg(index, 4, 10, QChar('0'))
                  .toStdString();
    if (d.deviations.any()) {
        const auto check = caseFromJson(caseToJson(rc));
        if (!check.ok()) {
            *error = QStringLiteral("sample %1 of %2: the deviations make the line invalid: %3")
                         .arg(spec.sample + 1)
                         .arg(at, check.errors.join(" "));
            return std::nullopt;
        }
    }
    return rc;
}

QJsonObject studyRunStatistics(const SimulationCase& c, const dynamics::SimulationResult& r) {
    const auto judged = study::judgePantographs(c, r);
    QJsonArray pantos;
    for (int p = 0; p < static_cast<int>(r.pantographs.size()); ++p) {
        QJsonObject o;
        for (auto st : study::allStatistics())
            if (!study::isLineWide(st))
                o[QString::fromStdString(study::statisticKey(st))] =
                    study::statisticValue(r, p, st);
        const auto& j = judged[static_cast<std::size_t>(p)];
        o["limit_ratio"] = std::isfinite(j.worstRatio) ? QJsonValue(j.worstRatio) : QJsonValue();
        o["limit_statistic"] = QString::fromStdString(study::statisticKey(j.worst));
        o["checks_failed"] = j.checksFailed;
        pantos.append(o);
    }
    // As built (issue 23): the droppers slack in the sample's static state, counted not refused.
    return QJsonObject{{"pantographs", pantos},
                       {"uplift_mm", study::statisticValue(r, 0, study::Statistic::UpliftMm)},
                       {"static_slack_droppers", r.staticSlackDroppers},
                       {"largest_static_slack_mm", r.largestStaticSlack * 1e3}};
}

StudyAccount accountStudy(const std::vector<StudyRunRecord>& runs, int pantographs) {
    StudyAccount a;
    a.runs = static_cast<int>(runs.size());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    a.pantographs.assign(static_cast<std::size_t>(std::max(0, pantographs)), {});
    for (auto& p : a.pantographs)
        p.worstRatio = nan;
    std::vector<study::PantographJudgement> overRuns(a.pantographs.size());
    for (auto& j : overRuns)
        j.worstRatio = nan;
    for (const StudyRunRecord& r : runs) {
        if (!r.done) {
            if (!r.error.isEmpty()) {
                ++a.failed;
                a.failures.emplace_back(r.index, r.error);
            }
            continue;
        }
        ++a.done;
        const QJsonArray ps = r.statistics.value("pantographs").toArray();
        for (std::size_t p = 0; p < a.pantographs.size(); ++p) {
            const QJsonObject o = ps.at(static_cast<int>(p)).toObject();
            const QJsonValue v = o.value("limit_ratio");
            const double x = v.isDouble() ? v.toDouble() : nan;
            auto& ap = a.pantographs[p];
            const int failedChecks = o.value("checks_failed").toInt();
            ap.runsFailing += failedChecks > 0 ? 1 : 0;
            overRuns[p].checksFailed += failedChecks;
            if (std::isfinite(x) &&
                (std::isnan(overRuns[p].worstRatio) || x > overRuns[p].worstRatio))
                overRuns[p].worstRatio = x;
            if (std::isfinite(x) && (std::isnan(ap.worstRatio) || x > ap.worstRatio)) {
                ap.worstRatio = x;
                ap.worstStatistic = o.value("limit_statistic").toString();
                ap.worstRun = r.index;
            }
        }
    }
    a.governing = study::governingPantograph(overRuns);
    return a;
}

QString accountSentence(const StudyAccount& a) {
    QString s = QObject::tr("%1 of %2 runs done, %3 failed").arg(a.done).arg(a.runs).arg(a.failed);
    if (a.notRun() > 0)
        s += QObject::tr(", %1 not run").arg(a.notRun());
    return s;
}

QString limitedQuantityWords(const QString& key) {
    if (key == "mean_N")
        return QObject::tr("Fm");
    if (key == "stat_min_N")
        return QObject::tr("Fm − 3σ");
    if (key == "loss_percent")
        return QObject::tr("contact loss");
    return QObject::tr("σ");
}

QString governingSentence(const StudyAccount& a) {
    if (a.governing < 0)
        return {};
    const auto& p = a.pantographs[static_cast<std::size_t>(a.governing)];
    return QObject::tr(
               "governing pantograph: %1 (%2 at %3 % of its limit in run %4; its verdict "
               "fails in %5 of %6 runs done)")
        .arg(a.governing + 1)
        .arg(limitedQuantityWords(p.worstStatistic))
        .arg(static_cast<int>(std::lround(p.worstRatio * 100.0)))
        .arg(p.worstRun + a.firstRunNumber)
        .arg(p.runsFailing)
        .arg(a.done);
}

QStringList failureLines(const StudyAccount& a) {
    QStringList out;
    for (const auto& [index, reason] : a.failures)
        out << QObject::tr("run %1: %2").arg(index + a.firstRunNumber).arg(reason);
    return out;
}

QJsonObject accountJson(const StudyAccount& a) {
    QJsonArray failed;
    for (const auto& [index, reason] : a.failures)
        failed.append(QJsonObject{{"run", index + a.firstRunNumber}, {"reason", reason}});
    QJsonArray pantos;
    for (std::size_t p = 0; p < a.pantographs.size(); ++p) {
        const auto& ap = a.pantographs[p];
        const bool judged = std::isfinite(ap.worstRatio);
        pantos.append(QJsonObject{
            {"pantograph", static_cast<int>(p) + 1},
            {"worst_limit_ratio", judged ? QJsonValue(ap.worstRatio) : QJsonValue()},
            {"worst_statistic", judged ? QJsonValue(ap.worstStatistic) : QJsonValue()},
            {"worst_run", judged ? QJsonValue(ap.worstRun + a.firstRunNumber) : QJsonValue()},
            {"runs_failing_verdict", ap.runsFailing}});
    }
    QString summary = accountSentence(a);
    if (a.governing >= 0)
        summary += "; " + governingSentence(a);
    return QJsonObject{
        {"runs", a.runs},
        {"runs_done", a.done},
        {"runs_failed", a.failed},
        {"failed_runs", failed},
        {"governing_pantograph", a.governing >= 0 ? QJsonValue(a.governing + 1) : QJsonValue()},
        {"pantograph_verdicts", pantos},
        {"summary", summary}};
}

}  // namespace catenaria::db
