#include "cli/case_loading.hpp"

#include <QFileInfo>

#include "db/case_json.hpp"
#include "db/catalogue.hpp"
#include "model/validation.hpp"

namespace catenaria::cli {

SimulationCase loadCase(const std::string& nameOrPath, const std::string& dbPath) {
    const QString arg = QString::fromStdString(nameOrPath);
    // A file: the JSON case file.
    if (QFileInfo(arg).isFile() || arg.endsWith(".json")) {
        const QString path = db::resolveCaseFile(arg);
        if (path.isEmpty())
            throw InputError("--case: the file " + nameOrPath + " does not exist.");
        auto r = db::readCaseFile(path);
        if (!r.ok())
            throw InputError(r.errors.join("\n").toStdString());
        return r.simulationCase;
    }
    // A name: in the catalogue (--db, or the user's, created seeded on first use), else bundled.
    QString error;
    const QString db =
        dbPath.empty() ? db::Catalogue::defaultPath() : QString::fromStdString(dbPath);
    auto catalogue = db::Catalogue::open(db, &error);
    if (!catalogue && !dbPath.empty())
        throw InputError("--db: " + error.toStdString());
    if (catalogue) {
        if (catalogue->caseNames().contains(arg)) {
            auto c = catalogue->loadCase(arg, &error);
            if (!c)
                throw InputError(error.toStdString());
            return *c;
        }
        if (!dbPath.empty())
            throw InputError("--case: there is no case \"" + nameOrPath + "\" in " + dbPath + ".");
    }
    const QString path = db::resolveCaseFile(arg);
    if (path.isEmpty())
        throw InputError("--case: \"" + nameOrPath +
                         "\" is neither a case file nor a case of the catalogue (" +
                         db::bundledCaseNames().join(", ").toStdString() + ", …).");
    auto r = db::readCaseFile(path);
    if (!r.ok())
        throw InputError(r.errors.join("\n").toStdString());
    return r.simulationCase;
}

}  // namespace catenaria::cli
