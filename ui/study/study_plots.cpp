#include "ui/study/study_plots.hpp"

#include <qcustomplot.h>

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

#include "study/study_statistics.hpp"

namespace catenaria::ui {
namespace {

const QColor kPalette[] = {QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),
                           QColor(148, 103, 189), QColor(140, 86, 75),  QColor(23, 190, 207)};

void prepare(QCustomPlot& p, const QString& title, const QString& xl, const QString& yl) {
    p.clearPlottables();
    p.clearItems();
    if (p.plotLayout()->rowCount() < 2) {
        p.plotLayout()->insertRow(0);
        p.plotLayout()->addElement(
            0, 0, new QCPTextElement(&p, title, QFont("DejaVu Sans", 11, QFont::Bold)));
    } else if (auto* t = qobject_cast<QCPTextElement*>(p.plotLayout()->element(0, 0))) {
        t->setText(title);
    }
    p.xAxis->setLabel(xl);
    p.yAxis->setLabel(yl);
    p.legend->setVisible(true);
    p.legend->setFont(QFont("DejaVu Sans", 8));
    p.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
}

void addLimit(QCustomPlot& p, const LimitCurve& l, double x0, double x1) {
    auto* g = p.addGraph();
    g->setName(l.label);
    g->setPen(QPen(l.upper ? QColor(200, 30, 30) : QColor(30, 60, 200), 1.5, Qt::DashLine));
    QVector<double> xs, ys;
    if (l.x.size() <= 1) {
        xs = {x0, x1};
        ys = {l.y.front(), l.y.front()};
    } else {
        xs = QVector<double>(l.x.begin(), l.x.end());
        ys = QVector<double>(l.y.begin(), l.y.end());
    }
    g->setData(xs, ys);
}

}  // namespace

void drawStudyChart(QCustomPlot& p, const StudyChart& chart) {
    prepare(p, chart.title, chart.xLabel, chart.yLabel);
    double x0 = 1e300, x1 = -1e300;
    for (const auto& s : chart.series)
        for (double x : s.x)
            x0 = std::min(x0, x), x1 = std::max(x1, x);
    for (double x : chart.failedX)
        x0 = std::min(x0, x), x1 = std::max(x1, x);
    if (x0 > x1)
        x0 = 0, x1 = 1;
    const double pad = x1 > x0 ? 0.04 * (x1 - x0) : std::max(1.0, 0.04 * std::abs(x0));
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
        const auto& s = chart.series[k];
        const QColor c = kPalette[k % std::size(kPalette)];
        bool several = false;
        for (const auto& v : s.values)
            several |= v.size() > 1;
        QVector<double> xs(s.x.begin(), s.x.end()), med, lo, hi, sx, sy;
        for (std::size_t i = 0; i < s.values.size(); ++i) {
            med << study::percentile(s.values[i], 50);
            lo << study::percentile(s.values[i], 5);
            hi << study::percentile(s.values[i], 95);
            for (double v : s.values[i])
                sx << s.x[i], sy << v;
        }
        const QString name = s.label.isEmpty() ? QString() : s.label + ": ";
        if (several) {
            auto* gl = p.addGraph();
            auto* gh = p.addGraph();
            gl->setData(xs, lo);
            gh->setData(xs, hi);
            gl->setPen(Qt::NoPen);
            gh->setPen(Qt::NoPen);
            QColor fill = c;
            fill.setAlpha(50);
            gh->setBrush(fill);
            gh->setChannelFillGraph(gl);
            gh->setName(name +
                        QCoreApplication::translate("StudyPlots", "5–95 % of the samples done"));
            p.legend->removeItem(p.legend->itemCount() - 2);  // the lower edge has no entry
            auto* dots = p.addGraph();
            dots->setData(sx, sy);
            dots->setLineStyle(QCPGraph::lsNone);
            dots->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, c.lighter(130), 4));
            dots->setName(name + QCoreApplication::translate("StudyPlots", "samples done"));
        }
        auto* g = p.addGraph();
        g->setData(xs, med);
        g->setPen(QPen(c, 2));
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, c, 6));
        g->setName(name + (several ? QCoreApplication::translate("StudyPlots",
                                                                 "median of the samples done")
                                   : QCoreApplication::translate("StudyPlots", "simulated")));
    }
    // A criterion of one point is a horizontal line across the chart (a sweep of one value).
    for (const auto& l : chart.limits)
        if (!l.y.empty())
            addLimit(p, l, l.x.size() > 1 ? x0 : x0 - pad, l.x.size() > 1 ? x1 : x1 + pad);
    p.rescaleAxes();
    p.xAxis->setRange(x0 - pad, x1 + pad);
    const QCPRange yr = p.yAxis->range();
    const double ypad = yr.size() > 0 ? 0.08 * yr.size() : 1.0;
    p.yAxis->setRange(yr.lower - ypad, yr.upper + 2.5 * ypad);
    if (!chart.failedX.empty()) {
        auto* f = p.addGraph();
        QVector<double> fx(chart.failedX.begin(), chart.failedX.end());
        f->setData(fx, QVector<double>(fx.size(), yr.lower - 0.5 * ypad));
        f->setLineStyle(QCPGraph::lsNone);
        f->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssCross, QPen(QColor(200, 0, 0), 2), QBrush(), 11));
        f->setName(chart.failedLabel);
    }
}

bool saveStudyChart(const StudyChart& chart, const QString& path, int w, int h, QString* error) {
    QCustomPlot plot;
    plot.resize(w, h);
    drawStudyChart(plot, chart);
    if (!plot.savePng(path, w, h)) {
        if (error)
            *error = QCoreApplication::translate("StudyPlots", "%1: cannot be written.").arg(path);
        return false;
    }
    return true;
}

void drawStudyHistogram(QCustomPlot& p, const StudyHistogram& h) {
    prepare(p, h.title, h.xLabel, QCoreApplication::translate("StudyPlots", "samples"));
    const int bins =
        h.bins > 0 ? h.bins
                   : std::max(5, static_cast<int>(
                                     std::lround(std::sqrt(static_cast<double>(h.values.size())))));
    const study::Histogram hist = study::histogram(h.values, bins);
    auto* bars = new QCPBars(p.xAxis, p.yAxis);
    QVector<double> keys, counts;
    for (std::size_t i = 0; i < hist.counts.size(); ++i) {
        keys << hist.lower + (static_cast<double>(i) + 0.5) * hist.width;
        counts << hist.counts[i];
    }
    bars->setData(keys, counts);
    bars->setWidth(hist.width * 0.95);
    bars->setBrush(QColor(31, 119, 180, 160));
    bars->setPen(QPen(QColor(31, 119, 180)));
    bars->setName(QCoreApplication::translate("StudyPlots", "%n sample(s)", nullptr,
                                              static_cast<int>(h.values.size())));
    double x0 = hist.lower, x1 = hist.lower + hist.width * bins;
    const double ymax = counts.isEmpty() ? 1 : *std::max_element(counts.begin(), counts.end());
    for (const auto& l : h.limits) {
        if (l.y.empty())
            continue;
        auto* g = p.addGraph();
        g->setName(l.label);
        g->setPen(QPen(l.upper ? QColor(200, 30, 30) : QColor(30, 60, 200), 1.5, Qt::DashLine));
        g->setData(QVector<double>{l.y.front(), l.y.front()}, QVector<double>{0, ymax * 1.3});
        x0 = std::min(x0, l.y.front());
        x1 = std::max(x1, l.y.front());
    }
    const double pad = x1 > x0 ? 0.08 * (x1 - x0) : 1.0;
    p.xAxis->setRange(x0 - pad, x1 + pad);
    p.yAxis->setRange(0, ymax * 1.35 + 0.5);
}

bool saveStudyHistogram(const StudyHistogram& h, const QString& path, int w, int ht,
                        QString* error) {
    QCustomPlot plot;
    plot.resize(w, ht);
    drawStudyHistogram(plot, h);
    if (!plot.savePng(path, w, ht)) {
        if (error)
            *error = QCoreApplication::translate("StudyPlots", "%1: cannot be written.").arg(path);
        return false;
    }
    return true;
}

}  // namespace catenaria::ui
