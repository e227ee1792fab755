#include "ui/report_pdf.hpp"

#include <qcustomplot.h>

#include <QDateTime>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <cmath>

#include "catenaria/version.hpp"
#include "post/statistics.hpp"
#include "statics/line_statics.hpp"
#include "ui/diagrams.hpp"

namespace catenaria::ui {
namespace {

// A simple flowing page writer: lines of text and tables, new pages as needed.
class Pages {
  public:
    Pages(QPdfWriter& w, QPainter& p) : m_writer(w), m_p(p) {
        m_width = w.width();
        m_height = w.height();
    }
    void newPage() {
        m_writer.newPage();
        m_y = 0;
        ++m_pages;
    }
    void heading(const QString& t) {
        ensure(160);
        m_p.setFont(QFont("DejaVu Sans", 14, QFont::Bold));
        m_y += 40;
        m_p.drawText(QRectF(0, m_y, m_width, 90), Qt::AlignLeft | Qt::AlignVCenter, t);
        m_y += 100;
    }
    void text(const QString& t, int size = 9) {
        m_p.setFont(QFont("DejaVu Sans", size));
        const QRectF r = m_p.boundingRect(QRectF(0, 0, m_width, 1e6), Qt::TextWordWrap, t);
        ensure(r.height() + 10);
        m_p.drawText(QRectF(0, m_y, m_width, r.height()), Qt::TextWordWrap, t);
        m_y += r.height() + 12;
    }
    // A table: header row and rows, columns of equal share unless widths (fractions) given.
    void table(const QStringList& header, const QList<QStringList>& rows,
               QList<double> widths = {}) {
        if (widths.isEmpty())
            for (int i = 0; i < header.size(); ++i)
                widths << 1.0 / header.size();
        const double rowH = 48;
        auto drawRow = [&](const QStringList& cells, bool bold) {
            ensure(rowH);
            m_p.setFont(QFont("DejaVu Sans", 7, bold ? QFont::Bold : QFont::Normal));
            double x = 0;
            for (int i = 0; i < cells.size() && i < widths.size(); ++i) {
                const double cw = widths[i] * m_width;
                m_p.drawText(QRectF(x + 6, m_y, cw - 12, rowH), Qt::AlignVCenter | Qt::AlignLeft,
                             cells[i]);
                x += cw;
            }
            m_p.setPen(QPen(QColor(200, 200, 200), 1));
            m_p.drawLine(QPointF(0, m_y + rowH), QPointF(m_width, m_y + rowH));
            m_p.setPen(Qt::black);
            m_y += rowH;
        };
        drawRow(header, true);
        for (const auto& r : rows) {
            if (m_y + rowH > m_height) {
                newPage();
                drawRow(header, true);
            }
            drawRow(r, false);
        }
        m_y += 30;
    }
    void plot(QCustomPlot& plot, double aspect) {
        const double h = m_width / aspect;
        ensure(h + 20);
        const QPixmap pix = plot.toPixmap(1600, static_cast<int>(1600 / aspect), 1.0);
        m_p.drawPixmap(QRectF(0, m_y, m_width, h), pix, pix.rect());
        m_y += h + 30;
    }
    int pages() const { return m_pages; }

  private:
    void ensure(double h) {
        if (m_y + h > m_height)
            newPage();
    }
    QPdfWriter& m_writer;
    QPainter& m_p;
    double m_width = 0, m_height = 0, m_y = 0;
    int m_pages = 1;
};

QString n(double v, int prec = 2) {
    return QString::number(v, 'f', prec);
}

}  // namespace

bool writeReport(const SimulationCase& c, const dynamics::SimulationResult& r, const QString& path,
                 ReportInfo* info, QString* error) {
    QPdfWriter writer(path);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(18, 18, 18, 18), QPageLayout::Millimeter);
    writer.setResolution(300);
    writer.setTitle(
        QObject::tr("Catenaria calculation report: %1").arg(QString::fromStdString(c.name)));
    writer.setCreator(QString("Catenaria ") + kVersionString);
    QPainter painter;
    if (!painter.begin(&writer)) {
        if (error)
            *error = QObject::tr("%1: the report cannot be written.").arg(path);
        return false;
    }
    Pages pg(writer, painter);
    const double kmh = msToKmh(c.operation.speed);

    // Title page.
    painter.setFont(QFont("DejaVu Sans", 22, QFont::Bold));
    painter.drawText(QRectF(0, 400, writer.width(), 200), Qt::AlignHCenter,
                     QObject::tr("Calculation report"));
    painter.setFont(QFont("DejaVu Sans", 16));
    painter.drawText(QRectF(0, 650, writer.width(), 150), Qt::AlignHCenter,
                     QString::fromStdString(c.name));
    painter.setFont(QFont("DejaVu Sans", 10));
    painter.drawText(QRectF(200, 900, writer.width() - 400, 600),
                     Qt::TextWordWrap | Qt::AlignHCenter, QString::fromStdString(c.description));
    painter.drawText(
        QRectF(0, 1700, writer.width(), 400), Qt::AlignHCenter,
        QObject::tr("Pantograph–catenary dynamic interaction\n%1 km/h, %2 pantograph(s)\n\n"
                    "Date: %3\nSoftware: Catenaria %4")
            .arg(kmh, 0, 'f', 0)
            .arg(c.train.size())
            .arg(QDateTime::currentDateTime().toString(Qt::ISODate))
            .arg(kVersionString));
    pg.newPage();

    // Inputs.
    pg.heading(QObject::tr("1. Inputs"));
    for (std::size_t i = 0; i < c.catenaries.size(); ++i) {
        const Catenary& cat = c.catenaries[i];
        pg.text(
            QObject::tr(
                "Catenary %1: %2. Contact wire %3 (%4 kg/m, EI %5 N·m²) at %6 kN; messenger %7 "
                "(%8 kg/m, EI %9 N·m²) at %10 kN; Rayleigh α %11 1/s, β %12 s; ends %13.")
                .arg(i + 1)
                .arg(QString::fromStdString(cat.name))
                .arg(QString::fromStdString(cat.contactWire.type.name))
                .arg(cat.contactWire.type.linearMass)
                .arg(cat.contactWire.type.ei)
                .arg(cat.contactWire.tension / 1e3)
                .arg(QString::fromStdString(cat.messengerWire.type.name))
                .arg(cat.messengerWire.type.linearMass)
                .arg(cat.messengerWire.type.ei)
                .arg(cat.messengerWire.tension / 1e3)
                .arg(cat.rayleighAlpha)
                .arg(cat.rayleighBeta)
                .arg(cat.ends == LineEnd::Fixed ? QObject::tr("fixed") : QObject::tr("anchored")));
        QList<QStringList> rows;
        const auto sx = cat.supportPositions();
        for (std::size_t s = 0; s < cat.spans.size(); ++s) {
            const Span& sp = cat.spans[s];
            rows << QStringList{QString::number(s + 1),
                                n(sx[s], 1),
                                n(sp.length, 1),
                                n(sp.start.contactHeight, 3),
                                n(sp.start.encumbrance, 3),
                                n(sp.presag * 1e3, 0),
                                QString::number(sp.droppers.size()),
                                sp.start.steadyArm.stiffness > 0 || sp.start.steadyArm.mass > 0
                                    ? QString("%1 kg, %2 N/m")
                                          .arg(sp.start.steadyArm.mass)
                                          .arg(sp.start.steadyArm.stiffness)
                                    : QObject::tr("none"),
                                sp.start.messengerSupport.fixed
                                    ? QObject::tr("fixed")
                                    : QString("%1 N/m").arg(sp.start.messengerSupport.stiffness)};
        }
        pg.table({QObject::tr("span"), QObject::tr("start x [m]"), QObject::tr("length [m]"),
                  QObject::tr("CW height [m]"), QObject::tr("encumbrance [m]"),
                  QObject::tr("pre-sag [mm]"), QObject::tr("droppers"), QObject::tr("steady arm"),
                  QObject::tr("messenger support")},
                 rows, {0.06, 0.1, 0.09, 0.11, 0.12, 0.1, 0.08, 0.16, 0.18});
    }
    QList<QStringList> prow;
    for (std::size_t i = 0; i < c.train.size(); ++i) {
        const auto& t = c.train[i].type;
        auto list = [](const std::vector<double>& v) {
            QStringList s;
            for (double x : v)
                s << QString::number(x);
            return s.join(", ");
        };
        prow << QStringList{QString::number(i + 1),  QString::fromStdString(t.name),
                            n(c.train[i].offset, 1), list(t.masses),
                            list(t.stiffness),       list(t.damping),
                            n(t.staticForce, 1),     QString::number(t.contactElements.size())};
    }
    pg.table({QObject::tr("#"), QObject::tr("pantograph"), QObject::tr("offset [m]"),
              QObject::tr("masses [kg]"), QObject::tr("springs [N/m]"),
              QObject::tr("dampers [N·s/m]"), QObject::tr("F0 [N]"), QObject::tr("contacts")},
             prow, {0.04, 0.26, 0.08, 0.12, 0.14, 0.14, 0.08, 0.1});
    const auto& s = c.solver;
    pg.text(QObject::tr("Operation: %1 km/h from x = %2 m to %3 m. Solver: %4, element ≤ %5 m, "
                        "time step %6 ms, "
                        "contact %7%8. Evaluation window %9–%10 m, filter 0–%11 Hz (4th-order "
                        "Butterworth, zero phase).")
                .arg(kmh, 0, 'f', 1)
                .arg(c.operation.startX)
                .arg(c.operation.endX)
                .arg(QString::fromStdString(r.integratorDescription))
                .arg(s.maxElementLength)
                .arg(r.timeStep * 1e3, 0, 'g', 4)
                .arg(s.contact == ContactMethod::Penalty ? QObject::tr("penalty")
                                                         : QObject::tr("Lagrange multipliers"))
                .arg(s.contact == ContactMethod::Penalty
                         ? QString(" %1 N/m").arg(s.contactStiffness)
                         : QString())
                .arg(c.evaluation.windowStart)
                .arg(c.evaluation.windowEnd)
                .arg(c.evaluation.filterCutoff));

    // Static results.
    pg.newPage();
    pg.heading(QObject::tr("2. Static results"));
    const auto st = statics::solveLineStatics(c);
    for (std::size_t i = 0; i < st.catenaries.size(); ++i) {
        const auto& cs = st.catenaries[i];
        pg.text(
            QObject::tr(
                "Catenary %1: %2 DOFs; largest difference between designed and solved contact-wire "
                "height at the droppers %3 m.")
                .arg(i + 1)
                .arg(cs.mesh->dofCount())
                .arg(cs.check.maxHeightError, 0, 'g', 3));
        QList<QStringList> rows;
        for (std::size_t d = 0; d < cs.design.droppers.size(); ++d) {
            const auto& md = cs.mesh->droppers()[d];
            const auto& dd = cs.design.droppers[d];
            rows << QStringList{QString::number(md.span + 1),
                                QString::number(md.index + 1),
                                n(md.x, 2),
                                n(dd.length, 4),
                                n(dd.geometricLength, 4),
                                n(dd.preload, 1)};
        }
        pg.table({QObject::tr("span"), QObject::tr("dropper"), QObject::tr("x [m]"),
                  QObject::tr("unstretched length [m]"), QObject::tr("static length [m]"),
                  QObject::tr("preload [N]")},
                 rows);
        const int span = static_cast<int>(c.catenaries[i].spans.size() - 1) / 2;
        const auto el = statics::contactWireElasticity(*cs.mesh, cs.matrices, span);
        QCustomPlot plot;
        plot.resize(1600, 600);
        QVector<double> x, y;
        for (std::size_t k = 0; k < el.x.size(); ++k)
            x << el.x[k], y << el.elasticity[k] * 1e3;
        plot.addGraph()->setData(x, y);
        plot.graph(0)->setPen(QPen(QColor(31, 119, 180), 2));
        plot.xAxis->setLabel(QObject::tr("position [m]"));
        plot.yAxis->setLabel(QObject::tr("elasticity [mm/N]"));
        plot.rescaleAxes();
        plot.yAxis->setRangeLower(0);
        plot.replot();
        pg.text(QObject::tr("Elasticity of the contact wire, span %1 (small force): support %2, "
                            "mid-span %3, max %4, "
                            "min %5 mm/N, non-uniformity %6 %.")
                    .arg(span + 1)
                    .arg(el.atSupport * 1e3, 0, 'f', 3)
                    .arg(el.atMidspan * 1e3, 0, 'f', 3)
                    .arg(el.max * 1e3, 0, 'f', 3)
                    .arg(el.min * 1e3, 0, 'f', 3)
                    .arg(el.nonuniformity() * 100, 0, 'f', 1));
        pg.plot(plot, 1600.0 / 600.0);
    }

    // The five diagrams, one page each.
    QCustomPlot plot;
    plot.resize(1600, 900);
    int number = 3;
    for (Diagram d : kAllDiagrams) {
        pg.newPage();
        pg.heading(QObject::tr("%1. %2").arg(number++).arg(diagramTitle(d)));
        const int h = d == Diagram::PositionTime ? 1300 : 900;
        plot.resize(1600, h);
        drawDiagram(plot, d, c, r);
        pg.plot(plot, 1600.0 / h);
    }

    // Statistics and checks.
    pg.newPage();
    pg.heading(QObject::tr("%1. Statistics and checks").arg(number++));
    const double target = post::en50367TargetMean(kmh);
    for (std::size_t i = 0; i < r.pantographs.size(); ++i) {
        const auto& t = r.pantographs[i].totalStats;
        pg.text(
            QObject::tr("Pantograph %1, contact force filtered 0–%2 Hz in the window (%3 samples):")
                .arg(i + 1)
                .arg(c.evaluation.filterCutoff)
                .arg(t.samples));
        QList<QStringList> rows;
        rows << QStringList{
            "Fm [N]", n(t.mean),
            QObject::tr("EN 50367 target for AC lines 0.00097·v² + 70 = %1 N").arg(n(target, 1)),
            t.mean <= target ? QObject::tr("below target") : QObject::tr("above target")};
        rows << QStringList{"σ [N]", n(t.sigma),
                            QObject::tr("EN 50367: σ ≤ 0.3·Fm = %1 N").arg(n(0.3 * t.mean, 1)),
                            t.sigma <= 0.3 * t.mean ? QObject::tr("pass") : QObject::tr("fail")};
        rows << QStringList{"Fm + 3σ [N]", n(t.statMax), "", ""};
        rows << QStringList{"Fm − 3σ [N]", n(t.statMin), QObject::tr("EN 50367: Fm − 3σ > 0"),
                            t.statMin > 0 ? QObject::tr("pass") : QObject::tr("fail")};
        rows << QStringList{QObject::tr("max [N]"), n(t.max), "", ""};
        rows << QStringList{QObject::tr("min [N]"), n(t.min), "", ""};
        rows << QStringList{QObject::tr("loss of contact [%]"), n(t.lossPercent, 3), "", ""};
        rows << QStringList{QObject::tr("largest uplift at the evaluated supports [mm]"),
                            n(r.maxUpliftAtEvaluatedSupports * 1e3, 1), "", ""};
        pg.table({QObject::tr("quantity"), QObject::tr("value"), QObject::tr("criterion"),
                  QObject::tr("verdict")},
                 rows, {0.3, 0.12, 0.43, 0.15});
    }
    const bool reference = c.name.rfind("en50318-2002", 0) == 0 &&
                           (std::abs(kmh - 250) < 1e-6 || std::abs(kmh - 300) < 1e-6);
    pg.text(
        reference
            ? QObject::tr(
                  "This is the EN 50318:2002 reference case: `catenaria-cli validate en50318-2002` "
                  "prints every quantity against the standard's accepted ranges.")
            : QObject::tr(
                  "EN 50318:2002 ranges apply to its reference case only; the values above are "
                  "reported as measured."));
    pg.heading(QObject::tr("%1. Run").arg(number));
    pg.text(QObject::tr("%1 DOFs, %2 steps of %3 ms, %4 s simulated in %5 s of solver time "
                        "(statics %6 s); at most %7 "
                        "droppers slack at once.")
                .arg(r.dofs)
                .arg(r.steps)
                .arg(r.timeStep * 1e3, 0, 'g', 4)
                .arg(r.simulatedTime, 0, 'f', 2)
                .arg(r.wallSeconds, 0, 'f', 2)
                .arg(r.staticsSeconds, 0, 'f', 3)
                .arg(r.maxSlackDroppers));
    painter.end();
    if (info)
        info->pages = pg.pages();
    return true;
}

}  // namespace catenaria::ui
