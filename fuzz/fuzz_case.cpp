// Fuzz target: any bytes as a case file. JSON parsing, the case reader (every field, unknown
// keys), validateCase and, for a case that validates, the run estimate and the run limits —
// everything `catenaria-cli run` does before it allocates the model. Must never crash, hang or
// trip a sanitizer; a refusal is a normal outcome.
#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstddef>
#include <cstdint>

#include "db/case_json.hpp"
#include "dynamics/run_estimate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject())
        return 0;
    const auto r = catenaria::db::caseFromJson(doc.object());
    if (r.ok()) {
        const auto e = catenaria::dynamics::estimateRun(r.simulationCase);
        (void)catenaria::dynamics::checkRunLimits(e, {});
        (void)catenaria::db::caseToJson(r.simulationCase);
    }
    return 0;
}
