#include "db/linkage_json.hpp"

namespace catenaria::db {
namespace {

struct Field {
    const char* key;
    double linkage::Linkage::*member;
};

const Field kFields[] = {
    {"a", &linkage::Linkage::a},
    {"b", &linkage::Linkage::b},
    {"c", &linkage::Linkage::c},
    {"d", &linkage::Linkage::d},
    {"phi_rad", &linkage::Linkage::phi},
    {"uG", &linkage::Linkage::uG},
    {"vG", &linkage::Linkage::vG},
    {"uD", &linkage::Linkage::uD},
    {"vD", &linkage::Linkage::vD},
    {"I_O", &linkage::Linkage::I_O},
    {"I_C", &linkage::Linkage::I_C},
    {"I_G", &linkage::Linkage::I_G},
    {"m_B", &linkage::Linkage::m_B},
    {"k_O", &linkage::Linkage::k_O},
    {"alpha_k_rad", &linkage::Linkage::alphaK},
    {"M_O", &linkage::Linkage::M_O},
    {"c_O", &linkage::Linkage::c_O},
    {"m_E", &linkage::Linkage::m_E},
    {"k_E", &linkage::Linkage::k_E},
    {"c_E", &linkage::Linkage::c_E},
    {"alpha_min_rad", &linkage::Linkage::alphaMin},
    {"alpha_max_rad", &linkage::Linkage::alphaMax},
};

}  // namespace

QJsonObject linkageToJson(const linkage::Linkage& l) {
    QJsonObject o{{"name", QString::fromStdString(l.name)}, {"branch", l.branch}};
    for (const auto& f : kFields)
        o[f.key] = l.*(f.member);
    return o;
}

linkage::Linkage linkageFromJson(const QJsonObject& o, QStringList* errors) {
    linkage::Linkage l;
    l.name = o.value("name").toString("linkage").toStdString();
    l.branch = o.value("branch").toInt(1);
    for (const auto& f : kFields) {
        const QJsonValue v = o.value(f.key);
        if (!v.isDouble()) {
            errors->append(QStringLiteral("linkage: field \"%1\" is %2.")
                               .arg(f.key, v.isUndefined() ? "missing" : "not a number"));
            continue;
        }
        l.*(f.member) = v.toDouble();
    }
    for (const auto& p : linkage::validateLinkage(l))
        errors->append(QString::fromStdString(p));
    return l;
}

}  // namespace catenaria::db
