// catenaria-cli linkage <file.json | --example> [--height h] [--json] [--save --db FILE]
// The pantograph's four-bar frame (paper section 3): the angles and the inertia and centrifugal
// coefficients over the working range, and the equivalent two-mass model at a working height.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlQuery>
#include <cmath>
#include <cstdio>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "db/catalogue.hpp"
#include "db/linkage_json.hpp"
#include "linkage/four_bar.hpp"
#include "model/validation.hpp"

namespace catenaria::cli {

int commandLinkage(int argc, char** argv) {
    const Args a =
        parseArgs(argc, argv, 2, {"--json", "--example", "--save"}, {"--height", "--db"});
    linkage::Linkage l;
    if (a.flag("--example")) {
        l = linkage::exampleLinkage();
    } else {
        if (a.positional.size() != 1)
            throw UsageError("linkage needs a file.json or --example");
        QFile f(QString::fromStdString(a.positional[0]));
        if (!f.open(QIODevice::ReadOnly))
            throw InputError(a.positional[0] + ": cannot be read.");
        QJsonParseError pe;
        const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
        if (!doc.isObject())
            throw InputError(a.positional[0] + ": not valid JSON (" +
                             pe.errorString().toStdString() + ").");
        QStringList errors;
        l = db::linkageFromJson(
            doc.object().contains("linkage") ? doc.object()["linkage"].toObject() : doc.object(),
            &errors);
        if (!errors.isEmpty())
            throw InputError(errors.join("\n").toStdString());
    }
    // The working height: given, or the middle of the range.
    double height;
    if (a.has("--height")) {
        height = parseNumber(a.option("--height"), "--height");
    } else {
        const auto s = linkage::solveFrame(l, 0.5 * (l.alphaMin + l.alphaMax));
        if (!s)
            throw InputError(
                "linkage: the loop does not close in the middle of the working range.");
        height = linkage::inertiaAt(l, *s).yD;
    }
    const double alpha0 = linkage::alphaForHeight(l, height);
    const auto eq = linkage::equivalentAt(l, alpha0);
    QJsonArray curve;
    const int n = 40;
    for (int i = 0; i <= n; ++i) {
        const double al = l.alphaMin + (l.alphaMax - l.alphaMin) * i / n;
        std::string why;
        const auto s = linkage::solveFrame(l, al, &why);
        if (!s)
            throw InputError("linkage: " + why);
        const auto in = linkage::inertiaAt(l, *s);
        const auto e = linkage::equivalentAt(l, al);
        curve.append(QJsonObject{{"alpha_rad", al},
                                 {"beta_rad", s->beta},
                                 {"gamma_rad", s->gamma},
                                 {"height_m", in.yD},
                                 {"I_kg", in.I},
                                 {"J", in.J},
                                 {"m_D_kg", e.m_D},
                                 {"k_D_N_per_m", e.k_D},
                                 {"F_N", e.F}});
    }
    const linkage::Equivalent& e = eq;
    if (a.flag("--save")) {
        QString error;
        auto cat = db::Catalogue::open(
            QString::fromStdString(a.option("--db", db::Catalogue::defaultPath().toStdString())),
            &error);
        if (!cat)
            throw InputError(error.toStdString());
        const PantographType p = linkage::lumpedPantograph(l, e);
        auto& dbh = cat->database();
        dbh.transaction();
        QSqlQuery q(dbh);
        q.prepare("INSERT OR IGNORE INTO linkages (name, definition, provenance) VALUES (?, ?, ?)");
        q.addBindValue(QString::fromStdString(l.name));
        q.addBindValue(
            QString::fromUtf8(QJsonDocument(db::linkageToJson(l)).toJson(QJsonDocument::Compact)));
        q.addBindValue(a.flag("--example") ? "bundled illustrative example [A]"
                                           : "from " + QString::fromStdString(a.positional[0]));
        bool ok = q.exec();
        q.prepare(
            "INSERT INTO pantographs (name, static_force_N, linkage_id, linkage_height_m, "
            "provenance) VALUES "
            "(?, ?, (SELECT id FROM linkages WHERE name = ?), ?, ?)");
        q.addBindValue(QString::fromStdString(p.name));
        q.addBindValue(p.staticForce);
        q.addBindValue(QString::fromStdString(l.name));
        q.addBindValue(height);
        q.addBindValue(QString::fromStdString(p.name) + " (equivalent model, eq. 14-15)");
        ok = ok && q.exec();
        const QVariant id = q.lastInsertId();
        for (std::size_t i = 0; ok && i < p.masses.size(); ++i) {
            q.prepare(
                "INSERT INTO pantograph_masses (pantograph_id, position, mass_kg, "
                "stiffness_N_per_m, damping_Ns_per_m) "
                "VALUES (?, ?, ?, ?, ?)");
            q.addBindValue(id);
            q.addBindValue(static_cast<int>(i));
            q.addBindValue(p.masses[i]);
            q.addBindValue(p.stiffness[i]);
            q.addBindValue(p.damping[i]);
            ok = q.exec();
        }
        q.prepare(
            "INSERT INTO pantograph_contacts (pantograph_id, position, stiffness_N_per_m) VALUES "
            "(?, 0, 0)");
        q.addBindValue(id);
        ok = ok && q.exec();
        if (!ok) {
            dbh.rollback();
            throw InputError("linkage --save: the pantograph \"" + p.name +
                             "\" cannot be saved (it may exist already).");
        }
        dbh.commit();
    }
    if (a.flag("--json")) {
        const QJsonObject o{{"linkage", db::linkageToJson(l)},
                            {"height_m", height},
                            {"alpha0_rad", alpha0},
                            {"curve", curve},
                            {"equivalent", QJsonObject{{"m_D_kg", e.m_D},
                                                       {"k_D_N_per_m", e.k_D},
                                                       {"F_N", e.F},
                                                       {"c_D_Ns_per_m", e.c_D},
                                                       {"m_E_kg", l.m_E},
                                                       {"k_E_N_per_m", l.k_E}}}};
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Indented).constData());
        return kExitOk;
    }
    std::printf("Linkage %s: a %.3f, b %.3f, c %.3f, d %.3f m, phi %.1f deg\n", l.name.c_str(), l.a,
                l.b, l.c, l.d, l.phi * 180 / 3.14159265358979);
    std::printf(
        "  alpha [deg]  beta [deg]  gamma [deg]  height [m]   I(alpha) [kg]   J [kg/m]   m_D [kg]  "
        "k_D [N/m]   F [N]\n");
    for (int i = 0; i < curve.size(); i += 4) {
        const QJsonObject c = curve[i].toObject();
        std::printf("  %10.1f %11.2f %12.2f %11.3f %15.2f %10.2f %10.2f %10.1f %7.1f\n",
                    c["alpha_rad"].toDouble() * 180 / 3.14159265358979,
                    c["beta_rad"].toDouble() * 180 / 3.14159265358979,
                    c["gamma_rad"].toDouble() * 180 / 3.14159265358979, c["height_m"].toDouble(),
                    c["I_kg"].toDouble(), c["J"].toDouble(), c["m_D_kg"].toDouble(),
                    c["k_D_N_per_m"].toDouble(), c["F_N"].toDouble());
    }
    std::printf(
        "Equivalent two-mass pantograph at %.3f m (alpha0 %.2f deg): head %.1f kg on %.0f N/m; "
        "frame m_D %.2f kg "
        "on k_D %.1f N/m; static force F %.1f N%s\n",
        height, alpha0 * 180 / 3.14159265358979, l.m_E, l.k_E, e.m_D, e.k_D, e.F,
        a.flag("--save") ? " (saved)" : "");
    return kExitOk;
}

}  // namespace catenaria::cli
