#include "db/study_json.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSaveFile>
#include <algorithm>
#include <cmath>

#include "study/study_plan.hpp"

namespace catenaria::db {
namespace {

const char* kFormat = "catenaria-study";
constexpr int kFormatVersion = 1;

QString quoted(const QString& s) {
    return QStringLiteral("\"%1\"").arg(s);
}

// Reports unknown keys of an object with the nearest known one.
void checkKeys(const QJsonObject& o, const QStringList& known, const QString& where,
               QStringList* errors) {
    for (const QString& k : o.keys())
        if (!known.contains(k))
            errors->append(QStringLiteral("%1: field %2 is not known; did you mean %3?")
                               .arg(where, quoted(k), quoted(nearestPath(k, known))));
}

bool number(const QJsonObject& o, const char* key, double* out, const QString& where,
            QStringList* errors, bool required) {
    const QJsonValue v = o.value(key);
    if (v.isUndefined()) {
        if (required)
            errors->append(QStringLiteral("%1: field \"%2\" is missing.").arg(where, key));
        return false;
    }
    if (!v.isDouble()) {
        errors->append(QStringLiteral("%1: field \"%2\" must be a number.").arg(where, key));
        return false;
    }
    *out = v.toDouble();
    return true;
}

std::optional<double> optionalNumber(const QJsonObject& o, const char* key, const QString& where,
                                     QStringList* errors) {
    double v = 0.0;
    if (number(o, key, &v, where, errors, false))
        return v;
    return std::nullopt;
}

std::vector<double> numbers(const QJsonObject& o, const char* key, const QString& where,
                            QStringList* errors) {
    std::vector<double> out;
    const QJsonValue v = o.value(key);
    if (!v.isArray()) {
        errors->append(
            QStringLiteral("%1: field \"%2\" must be a list of numbers.").arg(where, key));
        return out;
    }
    const QJsonArray a = v.toArray();
    for (int i = 0; i < a.size(); ++i) {
        if (!a[i].isDouble())
            errors->append(QStringLiteral("%1: entry %2 of \"%3\" must be a number.")
                               .arg(where)
                               .arg(i + 1)
                               .arg(key));
        out.push_back(a[i].toDouble());
    }
    return out;
}

study::IrregularityPsd readIrregularity(const QJsonObject& o, QStringList* errors) {
    const QString where = "study: deviations: irregularity";
    checkKeys(o,
              {"form", "wavelength_m", "psd_m3", "reference_wavelength_m", "exponent",
               "min_wavelength_m", "max_wavelength_m", "rms_m", "components"},
              where, errors);
    study::IrregularityPsd p;
    const QString form = o.value("form").toString("power_law");
    if (form == "table") {
        p.form = study::IrregularityPsd::Form::Table;
        p.tableWavelength = numbers(o, "wavelength_m", where, errors);
        p.tablePsd = numbers(o, "psd_m3", where, errors);
    } else if (form == "power_law") {
        p.form = study::IrregularityPsd::Form::PowerLaw;
        number(o, "psd_m3", &p.referencePsd, where, errors, true);
        number(o, "reference_wavelength_m", &p.referenceWavelength, where, errors, true);
        number(o, "exponent", &p.exponent, where, errors, true);
    } else {
        errors->append(where + ": field \"form\" must be \"table\" or \"power_law\".");
    }
    number(o, "min_wavelength_m", &p.minWavelength, where, errors, true);
    number(o, "max_wavelength_m", &p.maxWavelength, where, errors, true);
    p.rms = optionalNumber(o, "rms_m", where, errors);
    double components = p.components;
    if (number(o, "components", &components, where, errors, false)) {
        if (components != std::floor(components))
            errors->append(where + ": field \"components\" must be a whole number.");
        p.components = static_cast<int>(std::clamp(components, -1.0, 1e6));
    }
    return p;
}

// One path segment: a field name and, when it addresses a list entry, the index.
struct Segment {
    QString key;
    int index = -1;
};

bool parsePath(const QString& path, std::vector<Segment>* out) {
    static const QRegularExpression re(
        QStringLiteral("^([A-Za-z_][A-Za-z0-9_]*)(?:\\[(0|[1-9][0-9]{0,8})\\])?$"));
    for (const QString& part : path.split('.')) {
        const auto m = re.match(part);
        if (!m.hasMatch())
            return false;  // also an index of ten digits or more, or with a leading zero: no wrap
        out->push_back({m.captured(1), m.captured(2).isEmpty() ? -1 : m.captured(2).toInt()});
    }
    return !out->empty();
}

// Sets the number at segments[k…] inside `v`. Returns an error sentence or empty.
QString patchValue(QJsonValue& v, const std::vector<Segment>& seg, std::size_t k, double value,
                   const QString& done) {
    const Segment& s = seg[k];
    if (!v.isObject())
        return QStringLiteral("%1 is not an object").arg(quoted(done));
    QJsonObject o = v.toObject();
    const QString here = done.isEmpty() ? s.key : done + "." + s.key;
    if (!o.contains(s.key))
        return QStringLiteral("the case has no field %1").arg(quoted(here));
    QJsonValue child = o.value(s.key);
    QString err;
    if (s.index >= 0) {
        if (!child.isArray())
            return QStringLiteral("%1 is not a list").arg(quoted(here));
        QJsonArray a = child.toArray();
        if (s.index >= a.size())
            return QStringLiteral("%1 has %2 entries (0…%3), not entry %4")
                .arg(quoted(here))
                .arg(a.size())
                .arg(a.size() - 1)
                .arg(s.index);
        QJsonValue e = a[s.index];
        const QString at = QStringLiteral("%1[%2]").arg(here).arg(s.index);
        if (k + 1 == seg.size()) {
            if (!e.isDouble())
                return QStringLiteral("%1 is not a number").arg(quoted(at));
            e = value;
        } else if (err = patchValue(e, seg, k + 1, value, at); !err.isEmpty()) {
            return err;
        }
        a[s.index] = e;
        child = a;
    } else if (k + 1 == seg.size()) {
        if (!child.isDouble())
            return QStringLiteral("%1 is not a number").arg(quoted(here));
        child = value;
    } else if (err = patchValue(child, seg, k + 1, value, here); !err.isEmpty()) {
        return err;
    }
    o[s.key] = child;
    v = o;
    return {};
}

void collectPaths(const QJsonValue& v, const QString& at, QStringList* out) {
    if (v.isDouble()) {
        out->append(at);
    } else if (v.isObject()) {
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it)
            collectPaths(it.value(), at.isEmpty() ? it.key() : at + "." + it.key(), out);
    } else if (v.isArray()) {
        const QJsonArray a = v.toArray();
        for (int i = 0; i < a.size(); ++i)
            collectPaths(a[i], QStringLiteral("%1[%2]").arg(at).arg(i), out);
    }
}

int editDistance(const QString& a, const QString& b) {
    std::vector<int> prev(static_cast<std::size_t>(b.size()) + 1), cur(prev.size());
    for (std::size_t j = 0; j < prev.size(); ++j)
        prev[j] = static_cast<int>(j);
    for (int i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (int j = 1; j <= b.size(); ++j)
            cur[static_cast<std::size_t>(j)] = std::min(
                {prev[static_cast<std::size_t>(j)] + 1, cur[static_cast<std::size_t>(j - 1)] + 1,
                 prev[static_cast<std::size_t>(j - 1)] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev.back();
}

}  // namespace

StudyReadResult studyFromJson(const QJsonObject& root) {
    StudyReadResult r;
    QStringList* errors = &r.errors;
    auto& d = r.definition;
    if (root.value("format").toString() != kFormat) {
        errors->append(QStringLiteral("study: this is not a Catenaria study file (field "
                                      "\"format\" must be \"%1\").")
                           .arg(kFormat));
        return r;
    }
    const QJsonValue fv = root.value("format_version");
    if (!fv.isDouble() || fv.toDouble() != kFormatVersion) {
        errors->append(QStringLiteral("study: field \"format_version\" must be %1 (this program "
                                      "reads study files of version %1).")
                           .arg(kFormatVersion));
        return r;
    }
    checkKeys(root,
              {"format", "format_version", "name", "description", "base_case", "set", "parameters",
               "combine", "monte_carlo", "deviations", "statistics"},
              "study", errors);
    d.name = root.value("name").toString().toStdString();
    if (d.name.empty())
        errors->append("study: field \"name\" is missing.");
    d.description = root.value("description").toString().toStdString();
    d.baseCase = root.value("base_case").toString().toStdString();
    if (d.baseCase.empty())
        errors->append("study: field \"base_case\" (a case name or case file) is missing.");

    const QJsonObject set = root.value("set").toObject();
    for (auto it = set.begin(); it != set.end(); ++it) {
        if (!it.value().isDouble())
            errors->append(QStringLiteral("study: \"set\": the value of %1 must be a number.")
                               .arg(quoted(it.key())));
        r.fixed.emplace_back(it.key().toStdString(), it.value().toDouble());
    }

    const QJsonValue pv = root.value("parameters");
    if (!pv.isUndefined() && !pv.isArray())
        errors->append("study: field \"parameters\" must be a list.");
    const QJsonArray params = pv.toArray();
    for (int i = 0; i < params.size(); ++i) {
        const QString where = QStringLiteral("study: parameter %1").arg(i + 1);
        const QJsonObject o = params[i].toObject();
        checkKeys(o, {"path", "values", "from", "to", "step"}, where, errors);
        study::SweptParameter p;
        p.path = o.value("path").toString().toStdString();
        if (p.path.empty())
            errors->append(where + ": field \"path\" (e.g. \"operation.speed_kmh\") is missing.");
        if (o.contains("values")) {
            p.values = numbers(o, "values", where, errors);
        } else {
            double from = 0, to = 0, step = 0;
            const bool ok = number(o, "from", &from, where, errors, true) &
                            number(o, "to", &to, where, errors, true) &
                            number(o, "step", &step, where, errors, true);
            if (ok) {
                p.values = study::rangeValues(from, to, step);
                if (p.values.empty())
                    errors->append(QStringLiteral("%1: the range from %2 to %3 in steps of %4 "
                                                  "holds no value.")
                                       .arg(where)
                                       .arg(from)
                                       .arg(to)
                                       .arg(step));
            }
        }
        d.parameters.push_back(p);
    }
    const QString combine = root.value("combine").toString("grid");
    if (combine == "zip")
        d.combination = study::Combination::Zip;
    else if (combine != "grid")
        errors->append("study: field \"combine\" must be \"grid\" or \"zip\".");

    const QJsonObject mc = root.value("monte_carlo").toObject();
    checkKeys(mc, {"seed", "samples"}, "study: monte_carlo", errors);
    double seed = 1, samples = 1;
    number(mc, "seed", &seed, "study: monte_carlo", errors, false);
    number(mc, "samples", &samples, "study: monte_carlo", errors, false);
    if (seed < 0 || seed != std::floor(seed) || seed > 9007199254740992.0)
        errors->append("study: monte_carlo: field \"seed\" must be a whole number within 0…2^53.");
    if (samples != std::floor(samples) || samples < 1 || samples > study::kMaxRuns)
        errors->append(QStringLiteral("study: monte_carlo: field \"samples\" must be a whole "
                                      "number within 1…%1.")
                           .arg(study::kMaxRuns));
    d.seed = static_cast<std::uint64_t>(std::max(0.0, seed));
    d.samples = static_cast<int>(std::clamp(samples, 1.0, double(study::kMaxRuns)));

    if (root.contains("deviations")) {
        const QJsonObject dv = root.value("deviations").toObject();
        const QString where = "study: deviations";
        checkKeys(dv,
                  {"dropper_length_sigma_m", "dropper_position_sigma_m", "support_height_sigma_m",
                   "irregularity", "realization"},
                  where, errors);
        d.deviations.dropperLengthSigma =
            optionalNumber(dv, "dropper_length_sigma_m", where, errors);
        d.deviations.dropperPositionSigma =
            optionalNumber(dv, "dropper_position_sigma_m", where, errors);
        d.deviations.supportHeightSigma =
            optionalNumber(dv, "support_height_sigma_m", where, errors);
        if (dv.contains("irregularity"))
            d.deviations.irregularity =
                readIrregularity(dv.value("irregularity").toObject(), errors);
        // Issue 23: "as_built" (default) or the earlier "designed_heights", to compare.
        const QJsonValue rv = dv.value("realization");
        if (rv.toString() == QLatin1String("designed_heights"))
            d.deviations.realization = study::Realization::DesignedHeights;
        else if (!rv.isUndefined() && rv.toString() != QLatin1String("as_built"))
            errors->append(where + QStringLiteral(": field \"realization\" must be \"as_built\" "
                                                  "or \"designed_heights\"."));
    }

    if (root.contains("statistics")) {
        d.statistics.clear();
        QStringList known;
        for (auto s : study::allStatistics())
            known.append(QString::fromStdString(study::statisticKey(s)));
        for (const QJsonValue& v : root.value("statistics").toArray()) {
            const auto s = study::statisticFromKey(v.toString().toStdString());
            if (!s)
                errors->append(
                    QStringLiteral("study: field \"statistics\": %1 is not a "
                                   "statistic; did you mean %2?")
                        .arg(quoted(v.toString()), quoted(nearestPath(v.toString(), known))));
            else
                d.statistics.push_back(*s);
        }
    }
    if (errors->isEmpty())
        for (const auto& e : study::validateStudy(d))
            errors->append(QString::fromStdString(e));
    return r;
}

StudyReadResult readStudyFile(const QString& path) {
    QString error;
    const QJsonObject o = readJsonObject(path, &error);
    if (!error.isEmpty()) {
        StudyReadResult r;
        r.errors.append(error);
        return r;
    }
    StudyReadResult r = studyFromJson(o);
    // A base case given as a relative file path is relative to the study file.
    const QString base = QString::fromStdString(r.definition.baseCase);
    if (base.endsWith(".json") && QFileInfo(base).isRelative() && !path.startsWith(":/")) {
        const QString beside = QFileInfo(path).dir().filePath(base);
        if (QFileInfo(beside).isFile())
            r.definition.baseCase = beside.toStdString();
    }
    return r;
}

QJsonObject canonicalCaseJson(const SimulationCase& base) {
    return caseToJson(base);
}

QStringList checkStudyPaths(const StudyReadResult& study, const QJsonObject& base,
                            const QString& baseName) {
    QStringList errors;
    const QStringList valid = numericPaths(base);
    auto check = [&](const std::string& path, const QString& where) {
        QJsonObject copy = base;
        QString err;
        if (!patchCaseJson(copy, path, 0.0, &err))
            errors.append(QStringLiteral("%1: %2 in the case %3; the nearest valid path is %4.")
                              .arg(where, err, quoted(baseName),
                                   quoted(nearestPath(QString::fromStdString(path), valid))));
    };
    for (std::size_t i = 0; i < study.definition.parameters.size(); ++i)
        check(study.definition.parameters[i].path,
              QStringLiteral("study: parameter %1 (%2)")
                  .arg(i + 1)
                  .arg(quoted(QString::fromStdString(study.definition.parameters[i].path))));
    for (const auto& [path, value] : study.fixed)
        check(path, QStringLiteral("study: \"set\" %1").arg(quoted(QString::fromStdString(path))));
    return errors;
}

bool patchCaseJson(QJsonObject& caseJson, const std::string& path, double value, QString* error) {
    std::vector<Segment> seg;
    const QString p = QString::fromStdString(path);
    if (!parsePath(p, &seg)) {
        if (error)
            *error = QStringLiteral("%1 is not a path like \"catenaries[0].spans[3].length_m\"")
                         .arg(quoted(p));
        return false;
    }
    QJsonValue v = caseJson;
    const QString err = patchValue(v, seg, 0, value, {});
    if (!err.isEmpty()) {
        if (error)
            *error = err;
        return false;
    }
    caseJson = v.toObject();
    return true;
}

QStringList numericPaths(const QJsonObject& caseJson) {
    QStringList out;
    collectPaths(caseJson, {}, &out);
    out.removeAll("format_version");
    return out;
}

QString nearestPath(const QString& path, const QStringList& candidates) {
    QString best;
    int bestDistance = 1 << 30;
    for (const QString& c : candidates) {
        const int d = editDistance(path, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

QJsonObject pointCaseJson(const StudyReadResult& study, const QJsonObject& base,
                          const std::vector<double>& values, QString* error) {
    QJsonObject o = base;
    for (const auto& [path, value] : study.fixed)
        if (!patchCaseJson(o, path, value, error))
            return {};
    const auto& params = study.definition.parameters;
    for (std::size_t i = 0; i < params.size() && i < values.size(); ++i)
        if (!patchCaseJson(o, params[i].path, values[i], error))
            return {};
    return o;
}

QString resolveStudyFile(const QString& nameOrPath) {
    if (QFileInfo(nameOrPath).isFile())
        return nameOrPath;
    const QString bundled = QStringLiteral(":/studies/%1.json").arg(nameOrPath);
    if (QFile::exists(bundled))
        return bundled;
    return {};
}

QStringList bundledStudyNames() {
    QStringList names;
    for (const QString& f : QDir(":/studies").entryList({"*.json"}, QDir::Files, QDir::Name))
        names.append(QFileInfo(f).completeBaseName());
    return names;
}

bool writeJsonAtomically(const QString& path, const QJsonObject& object, QString* error) {
    QSaveFile file(path);  // writes a temporary file beside `path`, renamed on commit
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    file.write(QJsonDocument(object).toJson(QJsonDocument::Indented));
    if (!file.commit()) {
        if (error)
            *error = QStringLiteral("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    return true;
}

QJsonObject readJsonObject(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QStringLiteral("%1: cannot be read (%2).").arg(path, file.errorString());
        return {};
    }
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        if (error)
            *error = QStringLiteral("%1: not a valid JSON object (%2 at offset %3).")
                         .arg(path, pe.errorString())
                         .arg(pe.offset);
        return {};
    }
    return doc.object();
}

}  // namespace catenaria::db
