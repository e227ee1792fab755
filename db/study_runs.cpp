#include "db/study_runs.hpp"

#include <QJsonArray>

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

QJsonObject studyRunStatistics(const dynamics::SimulationResult& r) {
    QJsonArray pantos;
    for (int p = 0; p < static_cast<int>(r.pantographs.size()); ++p) {
        QJsonObject o;
        for (auto st : study::allStatistics())
            if (!study::isLineWide(st))
                o[QString::fromStdString(study::statisticKey(st))] =
                    study::statisticValue(r, p, st);
        pantos.append(o);
    }
    // As built (issue 23): the droppers slack in the sample's static state, counted not refused.
    return QJsonObject{{"pantographs", pantos},
                       {"uplift_mm", study::statisticValue(r, 0, study::Statistic::UpliftMm)},
                       {"static_slack_droppers", r.staticSlackDroppers},
                       {"largest_static_slack_mm", r.largestStaticSlack * 1e3}};
}

}  // namespace catenaria::db
