#include "cli/case_loading.hpp"

#include "db/case_json.hpp"
#include "model/validation.hpp"

namespace catenaria::cli {

SimulationCase loadCase(const std::string& nameOrPath) {
    const QString path = db::resolveCaseFile(QString::fromStdString(nameOrPath));
    if (path.isEmpty())
        throw InputError("--case: \"" + nameOrPath +
                         "\" is neither a case file nor a bundled case (" +
                         db::bundledCaseNames().join(", ").toStdString() + ").");
    auto r = db::readCaseFile(path);
    if (!r.ok())
        throw InputError(r.errors.join("\n").toStdString());
    return r.simulationCase;
}

}  // namespace catenaria::cli
