#include "db/as_built_csv.hpp"

#include <QFile>
#include <QFileInfo>
#include <QObject>
#include <QSaveFile>
#include <QTextStream>
#include <algorithm>
#include <cmath>
#include <map>

namespace catenaria::db {
namespace {

constexpr int kMaxErrors = 5;
constexpr int kMaxRows = 1000000;

QString number(double v, int decimals) {
    return QString::number(v, 'f', decimals);
}

// Lines of a small CSV file: the header's columns by name, then the cells of each row with its
// line number. Errors go to `errors` (at most kMaxErrors).
struct Table {
    QStringList header;
    std::vector<std::pair<int, QStringList>> rows;
};

bool readTable(const QString& path, Table& t, QStringList& errors) {
    QFile file(path);
    const QString name = QFileInfo(path).fileName();
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        errors << QObject::tr("%1: cannot be read (%2).").arg(name, file.errorString());
        return false;
    }
    QTextStream in(&file);
    int lineNo = 0;
    while (!in.atEnd()) {
        const QString line = in.readLine().trimmed();
        ++lineNo;
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        QStringList cells = line.split(',');
        for (QString& c : cells)
            c = c.trimmed();
        if (t.header.isEmpty()) {
            t.header = cells;
            continue;
        }
        if (static_cast<int>(t.rows.size()) >= kMaxRows) {
            errors << QObject::tr("%1, line %2: the file has more than a million rows.")
                          .arg(name)
                          .arg(lineNo);
            return false;
        }
        t.rows.emplace_back(lineNo, cells);
    }
    if (t.header.isEmpty()) {
        errors << QObject::tr("%1: the file is empty (it needs a header line naming the columns).")
                      .arg(name);
        return false;
    }
    return true;
}

}  // namespace

QString scheduleCsv(const std::vector<statics::ScheduleRow>& rows) {
    QString out;
    QTextStream s(&out);
    s << "# Catenaria dropper schedule: one row per dropper; lengths in m (to 0.1 um) and in mm "
         "(rounded, for cutting)\n";
    s << "catenary,span,dropper,stitch_support,dropper_type,track_position_m,from_span_start_m,"
         "from_support_m,unstretched_length_m,unstretched_length_mm,clamp_to_clamp_m,"
         "designed_contact_height_m,static_contact_height_m,static_force_N,slack_mm\n";
    for (const auto& r : rows) {
        QString type = QString::fromStdString(r.type);
        type.replace(',', ';');
        s << r.catenary + 1 << ',' << r.span + 1 << ',' << r.dropper + 1 << ','
          << (r.stitchSupport >= 0 ? QString::number(r.stitchSupport + 1) : QString()) << ','
          << type << ',' << number(r.trackPosition, 4) << ',' << number(r.fromSpanStart, 4) << ','
          << number(r.fromSupport, 4) << ',' << number(r.unstretchedLength, 10) << ','
          << std::lround(r.unstretchedLength * 1e3) << ',' << number(r.clampToClamp, 4) << ','
          << number(r.designedHeight, 4) << ',' << number(r.staticHeight, 4) << ','
          << number(r.staticForce, 2) << ',' << number(r.slack * 1e3, 2) << '\n';
    }
    return out;
}

bool writeScheduleCsv(const QString& path, const std::vector<statics::ScheduleRow>& rows,
                      QString* error) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text) ||
        f.write(scheduleCsv(rows).toUtf8()) < 0 || !f.commit()) {
        if (error)
            *error = QObject::tr("the dropper schedule could not be written to %1 (%2).")
                         .arg(path, f.errorString());
        return false;
    }
    return true;
}

CutLengthsFile readCutLengths(const QString& path) {
    CutLengthsFile out;
    Table t;
    if (!readTable(path, t, out.errors))
        return out;
    const QString name = QFileInfo(path).fileName();
    const int cCat = t.header.indexOf("catenary"), cSpan = t.header.indexOf("span"),
              cDrop = t.header.indexOf("dropper"), cStitch = t.header.indexOf("stitch_support");
    int cLen = t.header.indexOf("length_m");
    if (cLen < 0)
        cLen = t.header.indexOf("unstretched_length_m");
    if (cLen < 0)
        cLen = t.header.indexOf("cut_length_m");
    if (cSpan < 0 || cDrop < 0 || cLen < 0) {
        out.errors << QObject::tr(
                          "%1: the header must name the columns span, dropper and length_m "
                          "(the dropper's length as cut, in m).")
                          .arg(name);
        return out;
    }
    for (const auto& row : t.rows) {
        const int line = row.first;  // not a structured binding: lambdas below use it (clang-14)
        const QStringList& cells = row.second;
        if (out.errors.size() >= kMaxErrors)
            break;
        auto fail = [&](const QString& why) {
            out.errors << QObject::tr("%1, line %2: %3").arg(name).arg(line).arg(why);
        };
        auto index = [&](int col, bool optional, int& v, const char* what) {
            if (col < 0 || col >= cells.size() || cells[col].isEmpty()) {
                if (!optional)
                    fail(QObject::tr("the %1 number is missing.").arg(QObject::tr(what)));
                return optional;
            }
            bool ok = false;
            v = cells[col].toInt(&ok);
            if (!ok || v < 1) {
                fail(QObject::tr("the %1 number \"%2\" is not a whole number from 1 on.")
                         .arg(QObject::tr(what), cells[col]));
                return false;
            }
            --v;
            return true;
        };
        CutLengthRow r;
        r.line = line;
        int stitch = 0;
        bool hasStitch = cStitch >= 0 && cStitch < cells.size() && !cells[cStitch].isEmpty();
        if (!index(cCat, true, r.catenary, QT_TRANSLATE_NOOP("QObject", "catenary")) ||
            !index(cSpan, hasStitch, r.span, QT_TRANSLATE_NOOP("QObject", "span")) ||
            !index(cDrop, false, r.dropper, QT_TRANSLATE_NOOP("QObject", "dropper")) ||
            (hasStitch &&
             !index(cStitch, false, stitch, QT_TRANSLATE_NOOP("QObject", "stitch support"))))
            continue;
        if (hasStitch)
            r.stitchSupport = stitch;
        bool ok = false;
        r.length = cLen < cells.size() ? cells[cLen].toDouble(&ok) : 0.0;
        if (!ok || !std::isfinite(r.length) || !(r.length > 0.0) || !(r.length < 20.0)) {
            fail(QObject::tr("the length \"%1\" is not a length in m within (0, 20).")
                     .arg(cLen < cells.size() ? cells[cLen] : QString()));
            continue;
        }
        out.rows.push_back(r);
    }
    if (out.errors.isEmpty() && out.rows.empty())
        out.errors << QObject::tr("%1: the file has no dropper rows.").arg(name);
    return out;
}

QStringList applyCutLengths(SimulationCase& c, const CutLengthsFile& file, const QString& name) {
    QStringList errors = file.errors;
    if (!errors.isEmpty())
        return errors;
    SimulationCase out = c;
    for (const auto& r : file.rows) {
        if (errors.size() >= kMaxErrors)
            break;
        auto fail = [&](const QString& why) {
            errors << QObject::tr("%1, line %2: %3").arg(name).arg(r.line).arg(why);
        };
        if (r.catenary >= static_cast<int>(out.catenaries.size())) {
            fail(QObject::tr("the case has no catenary %1.").arg(r.catenary + 1));
            continue;
        }
        Catenary& cat = out.catenaries[static_cast<std::size_t>(r.catenary)];
        if (r.stitchSupport >= 0) {
            if (r.stitchSupport > static_cast<int>(cat.spans.size())) {
                fail(QObject::tr("catenary %1 has no support %2.")
                         .arg(r.catenary + 1)
                         .arg(r.stitchSupport + 1));
                continue;
            }
            Support& sup = r.stitchSupport < static_cast<int>(cat.spans.size())
                               ? cat.spans[static_cast<std::size_t>(r.stitchSupport)].start
                               : cat.lastSupport;
            if (!sup.stitchWire || r.dropper >= static_cast<int>(sup.stitchWire->droppers.size())) {
                fail(QObject::tr("support %1 of catenary %2 has no stitch dropper %3.")
                         .arg(r.stitchSupport + 1)
                         .arg(r.catenary + 1)
                         .arg(r.dropper + 1));
                continue;
            }
            sup.stitchWire->droppers[static_cast<std::size_t>(r.dropper)].cutLength = r.length;
            continue;
        }
        if (r.span >= static_cast<int>(cat.spans.size())) {
            fail(QObject::tr("catenary %1 has no span %2 (it has %3).")
                     .arg(r.catenary + 1)
                     .arg(r.span + 1)
                     .arg(cat.spans.size()));
            continue;
        }
        Span& span = cat.spans[static_cast<std::size_t>(r.span)];
        if (r.dropper >= static_cast<int>(span.droppers.size())) {
            fail(QObject::tr("span %1 of catenary %2 has no dropper %3 (it has %4).")
                     .arg(r.span + 1)
                     .arg(r.catenary + 1)
                     .arg(r.dropper + 1)
                     .arg(span.droppers.size()));
            continue;
        }
        span.droppers[static_cast<std::size_t>(r.dropper)].cutLength = r.length;
    }
    if (errors.isEmpty())
        c = std::move(out);
    return errors;
}

HeightProfileFile readHeightProfile(const QString& path) {
    HeightProfileFile out;
    Table t;
    if (!readTable(path, t, out.errors))
        return out;
    const QString name = QFileInfo(path).fileName();
    const int cCat = t.header.indexOf("catenary"), cX = t.header.indexOf("position_m"),
              cH = t.header.indexOf("height_m");
    if (cX < 0 || cH < 0) {
        out.errors << QObject::tr(
                          "%1: the header must name the columns position_m and height_m (the "
                          "contact-wire height in m along the track).")
                          .arg(name);
        return out;
    }
    std::map<int, double> last;
    for (const auto& row : t.rows) {
        const int line = row.first;  // not a structured binding: lambdas below use it (clang-14)
        const QStringList& cells = row.second;
        if (out.errors.size() >= kMaxErrors)
            break;
        auto fail = [&](const QString& why) {
            out.errors << QObject::tr("%1, line %2: %3").arg(name).arg(line).arg(why);
        };
        HeightPoint p;
        p.line = line;
        bool okX = false, okH = false;
        if (cCat >= 0 && cCat < cells.size() && !cells[cCat].isEmpty()) {
            bool ok = false;
            p.catenary = cells[cCat].toInt(&ok) - 1;
            if (!ok || p.catenary < 0) {
                fail(QObject::tr("the catenary number \"%1\" is not a whole number from 1 on.")
                         .arg(cells[cCat]));
                continue;
            }
        }
        p.position = cX < cells.size() ? cells[cX].toDouble(&okX) : 0.0;
        p.height = cH < cells.size() ? cells[cH].toDouble(&okH) : 0.0;
        if (!okX || !std::isfinite(p.position)) {
            fail(QObject::tr("the position \"%1\" is not a number in m.")
                     .arg(cX < cells.size() ? cells[cX] : QString()));
            continue;
        }
        if (!okH || !std::isfinite(p.height) || !(p.height > 0.0) || !(p.height < 20.0)) {
            fail(QObject::tr("the height \"%1\" is not a contact-wire height in m within (0, 20).")
                     .arg(cH < cells.size() ? cells[cH] : QString()));
            continue;
        }
        const auto prev = last.find(p.catenary);
        if (prev != last.end() && !(p.position > prev->second)) {
            fail(QObject::tr(
                     "the position %1 m does not follow the previous one (%2 m): positions must "
                     "increase.")
                     .arg(p.position)
                     .arg(prev->second));
            continue;
        }
        last[p.catenary] = p.position;
        out.points.push_back(p);
    }
    if (out.errors.isEmpty() && out.points.size() < 2)
        out.errors << QObject::tr("%1: the profile needs at least two points.").arg(name);
    return out;
}

QStringList applyHeightProfile(SimulationCase& c, const HeightProfileFile& file,
                               const QString& name) {
    QStringList errors = file.errors;
    if (!errors.isEmpty())
        return errors;
    SimulationCase out = c;
    std::map<int, std::vector<const HeightPoint*>> byCat;
    for (const auto& p : file.points)
        byCat[p.catenary].push_back(&p);
    for (const auto& [ci, pts] : byCat) {
        if (ci >= static_cast<int>(out.catenaries.size())) {
            errors << QObject::tr("%1, line %2: the case has no catenary %3.")
                          .arg(name)
                          .arg(pts.front()->line)
                          .arg(ci + 1);
            continue;
        }
        Catenary& cat = out.catenaries[static_cast<std::size_t>(ci)];
        const auto sx = cat.supportPositions();
        bool outside = false;  // one refusal per catenary: the first dropper outside
        for (std::size_t s = 0; s < cat.spans.size() && !outside; ++s)
            for (std::size_t d = 0; d < cat.spans[s].droppers.size() && !outside; ++d) {
                Dropper& dr = cat.spans[s].droppers[d];
                const double x = sx[s] + dr.position;
                if (pts.size() < 2 || x < pts.front()->position || x > pts.back()->position) {
                    errors << QObject::tr(
                                  "%1: catenary %2, span %3, dropper %4 at %5 m lies outside the "
                                  "measured stretch (%6 – %7 m).")
                                  .arg(name)
                                  .arg(ci + 1)
                                  .arg(s + 1)
                                  .arg(d + 1)
                                  .arg(x)
                                  .arg(pts.front()->position)
                                  .arg(pts.back()->position);
                    outside = true;
                    continue;
                }
                const auto hi = std::lower_bound(
                    pts.begin(), pts.end(), x,
                    [](const HeightPoint* p, double v) { return p->position < v; });
                const HeightPoint* b = *hi;
                const HeightPoint* a = hi == pts.begin() ? b : *(hi - 1);
                const double w = b->position > a->position
                                     ? (x - a->position) / (b->position - a->position)
                                     : 0.0;
                dr.contactHeight = a->height + w * (b->height - a->height);
            }
    }
    if (errors.isEmpty())
        c = std::move(out);
    return errors;
}

}  // namespace catenaria::db
