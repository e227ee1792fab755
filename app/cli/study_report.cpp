#include "cli/study_report.hpp"

#include <QDir>
#include <QFile>
#include <QFont>
#include <QImage>
#include <QJsonArray>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>

#include "catenaria/version.hpp"
#include "db/study_json.hpp"

namespace catenaria::cli {
namespace {

QString esc(const QString& s) {
    return s.toHtmlEscaped();
}

// One CSV line split into fields (a quoted field may hold commas and doubled quotes).
QStringList csvFields(const QString& line) {
    QStringList out;
    QString cur;
    bool quoted = false;
    for (int i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                cur += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                cur += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out << cur;
            cur.clear();
        } else {
            cur += c;
        }
    }
    out << cur;
    return out;
}

// study.csv as an HTML table (numbers rounded for reading; the CSV keeps every digit).
QString csvTable(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return {};
    QString html =
        "<table border='1' cellspacing='0' cellpadding='1' width='100%' style='font-size:6.5pt'>";
    bool header = true;
    int reason = -1;  // the failed runs' reasons are listed above the table, whole
    while (!f.atEnd()) {
        const QStringList cells = csvFields(QString::fromUtf8(f.readLine()).trimmed());
        if (header)
            reason = static_cast<int>(cells.indexOf("reason"));
        html += "<tr>";
        for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
            if (i == reason)
                continue;
            const QString& c = cells[i];
            bool number = false;
            const double v = c.toDouble(&number);
            const QString text = header || !number || c == QString::number(static_cast<int>(v))
                                     ? c
                                     : QString::number(v, 'f', 2);
            html += header ? "<th>" + esc(QString(text).replace('_', ' ')) + "</th>"
                           : "<td align='right'>" + esc(text) + "</td>";
        }
        html += "</tr>";
        header = false;
    }
    return html + "</table>";
}

}  // namespace

int writeStudyReport(const PreparedStudy& s, const QString& summary, QString* error) {
    const QDir dir(s.dir);
    const QJsonObject study = s.input.value("study").toObject();
    QTextDocument doc;
    QFont font = doc.defaultFont();
    font.setPointSizeF(9.0);
    doc.setDefaultFont(font);
    QString html;
    html += "<h1>" + esc(QObject::tr("Study %1").arg(s.name)) + "</h1>";
    html += "<p>" + esc(study.value("description").toString()) + "</p>";
    html += "<p>" +
            esc(QObject::tr("Base case: %1. Runs: %2 (%3 sample(s) per parameter point). "
                            "Catenaria %4.")
                    .arg(study.value("base_case").toString())
                    .arg(s.runs)
                    .arg(s.samples)
                    .arg(QString::fromLatin1(kVersionString))) +
            "</p>";
    // What the statistics are of, before any of them: n of N runs done, k failed (each with
    // its reason), and the governing pantograph.
    const QJsonObject table = db::readJsonObject(dir.filePath("study.json"));
    html += "<p><b>" + esc(table.value("summary").toString()) + "</b></p>";
    const QJsonArray failed = table.value("failed_runs").toArray();
    if (!failed.isEmpty()) {
        html += "<p>" + esc(QObject::tr("Failed runs (not in the statistics):")) + "</p><ul>";
        for (const auto& f : failed)
            html += "<li>" +
                    esc(QObject::tr("run %1: %2")
                            .arg(f.toObject().value("run").toInt())
                            .arg(f.toObject().value("reason").toString())) +
                    "</li>";
        html += "</ul>";
    }
    html += "<h2>" + esc(QObject::tr("Summary")) +
            "</h2><p style='font-family:monospace; font-size:7pt; white-space:pre-wrap'>" +
            esc(summary) + "</p>";
    html += "<h2>" + esc(QObject::tr("Every run")) + "</h2>" + csvTable(dir.filePath("study.csv"));
    html += "<h2>" + esc(QObject::tr("Charts")) + "</h2>";
    const QDir plots(dir.filePath("plots"));
    for (const QString& png : plots.entryList({"*.png"}, QDir::Files, QDir::Name)) {
        const QUrl url = QUrl::fromLocalFile(plots.filePath(png));
        QImage image(plots.filePath(png));
        if (image.isNull())
            continue;
        doc.addResource(QTextDocument::ImageResource, url, image);
        html += QStringLiteral("<p><img src='%1' width='560'></p>").arg(url.toString());
    }
    doc.setHtml(html);
    const QString path = dir.filePath("study.pdf");
    QPdfWriter pdf(path);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setResolution(96);
    pdf.setTitle(QObject::tr("Study %1").arg(s.name));
    pdf.setCreator(QStringLiteral("Catenaria %1").arg(QString::fromLatin1(kVersionString)));
    // Without a page size of its own the document is laid out on the writer's pages and
    // QTextDocument::print numbers them at the foot.
    doc.print(&pdf);
    if (!QFile::exists(path)) {
        *error = QObject::tr("the study report %1 could not be written.").arg(path);
        return -1;
    }
    doc.setPageSize(QSizeF(pdf.width(), pdf.height()));
    return doc.pageCount();
}

}  // namespace catenaria::cli
