#include "db/stitch_json.hpp"

#include <QJsonArray>

#include "db/study_json.hpp"

namespace catenaria::db {
namespace {

double number(const QJsonObject& o, const char* key, const QString& where, QStringList* errors) {
    const QJsonValue v = o.value(key);
    if (v.isUndefined())
        errors->append(where + QStringLiteral(": field \"%1\" is missing.").arg(key));
    else if (!v.isDouble())
        errors->append(where + QStringLiteral(": field \"%1\" must be a number.").arg(key));
    return v.toDouble();
}

// Every key of `o` not in `known` is refused, with the nearest known key (as the case reader
// does for every other object).
void unknownKeys(const QJsonObject& o, const QStringList& known, const QString& where,
                 QStringList* errors) {
    for (const QString& k : o.keys())
        if (!known.contains(k))
            errors->append(where + QStringLiteral(": unknown key \"%1\"; did you mean \"%2\"?")
                                       .arg(k, nearestPath(k, known)));
}

}  // namespace

std::optional<StitchWire> readStitchWire(const QJsonObject& support, const QString& where,
                                         QStringList* errors,
                                         const std::map<QString, WireType>& wires,
                                         const std::map<QString, DropperType>& droppers) {
    const QJsonValue v = support.value("stitch_wire");
    if (v.isUndefined())
        return std::nullopt;
    const QString w = where + ", stitch wire";
    if (!v.isObject()) {
        errors->append(where + ": field \"stitch_wire\" must be an object.");
        return std::nullopt;
    }
    const QJsonObject o = v.toObject();
    unknownKeys(o, {"type", "tension_N", "length_m", "droppers"}, w, errors);
    StitchWire s;
    const QString type = o.value("type").toString();
    const auto it = wires.find(type);
    if (type.isEmpty())
        errors->append(w + ": field \"type\" (a wire type name) is missing.");
    else if (it == wires.end())
        errors->append(
            w + QStringLiteral(": wire type \"%1\" is not defined in \"wire_types\".").arg(type));
    else
        s.type = it->second;
    s.tension = number(o, "tension_N", w, errors);
    s.length = number(o, "length_m", w, errors);
    const QJsonValue dv = o.value("droppers");
    if (!dv.isArray()) {
        errors->append(w + ": field \"droppers\" (an array) is missing.");
        return s;
    }
    const QJsonArray dl = dv.toArray();
    for (int i = 0; i < dl.size(); ++i) {
        const QString dw = where + QStringLiteral(", stitch dropper %1").arg(i + 1);
        if (!dl[i].isObject()) {
            errors->append(dw + ": must be an object.");
            continue;
        }
        const QJsonObject d = dl[i].toObject();
        unknownKeys(d, {"x_m", "type", "cut_length_m"}, dw, errors);
        StitchDropper sd;
        sd.position = number(d, "x_m", dw, errors);
        const QString dt = d.value("type").toString();
        const auto dit = droppers.find(dt);
        if (dit == droppers.end())
            errors->append(
                dw + QStringLiteral(": dropper type \"%1\" is not defined in \"dropper_types\".")
                         .arg(dt));
        else
            sd.type = dit->second;
        if (d.contains("cut_length_m"))
            sd.cutLength = number(d, "cut_length_m", dw, errors);
        s.droppers.push_back(sd);
    }
    return s;
}

QJsonObject writeStitchWire(const StitchWire& s) {
    QJsonArray dl;
    for (const auto& d : s.droppers) {
        QJsonObject dj{{"x_m", d.position}, {"type", QString::fromStdString(d.type.name)}};
        if (d.cutLength)
            dj["cut_length_m"] = *d.cutLength;
        dl.append(dj);
    }
    return QJsonObject{{"type", QString::fromStdString(s.type.name)},
                       {"tension_N", s.tension},
                       {"length_m", s.length},
                       {"droppers", dl}};
}

}  // namespace catenaria::db
