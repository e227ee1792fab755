// Fuzz target: any bytes as a study file. The study reader (parameters, ranges, Monte Carlo,
// deviations, statistics) and, for a study that reads, its paths checked against the base case
// and the first point's case patched — what `catenaria-cli study` does before any run.
#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstddef>
#include <cstdint>

#include "db/case_json.hpp"
#include "db/study_json.hpp"
#include "model/reference_cases.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace catenaria;
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject())
        return 0;
    const auto s = db::studyFromJson(doc.object());
    if (!s.ok())
        return 0;
    static const SimulationCase base = en50318Case(250.0);
    static const QJsonObject canonical = db::canonicalCaseJson(base);
    if (!db::checkStudyPaths(s, canonical, "fuzz").isEmpty())
        return 0;
    std::vector<double> first;
    for (const auto& p : s.definition.parameters)
        first.push_back(p.values.empty() ? 0.0 : p.values.front());
    QString error;
    const QJsonObject point = db::pointCaseJson(s, canonical, first, &error);
    if (error.isEmpty())
        (void)db::caseFromJson(point);
    return 0;
}
