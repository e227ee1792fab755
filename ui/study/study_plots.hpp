// Charts of a study (QCustomPlot, rendered offscreen to PNG): a statistic against the swept
// parameter — one curve per combination of the other parameters; with Monte Carlo samples the
// median, the 5–95 % band and every sample — with the criteria drawn as dashed limit curves;
// and the histogram of a statistic over the samples of one parameter point. Needs a
// QApplication (the offscreen platform is enough). Words come in already translated.
#pragma once

#include <QString>
#include <vector>

class QCustomPlot;

namespace catenaria::ui {

// A criterion drawn on a chart: y = limit(x) through the given points (one point: a
// horizontal line), "upper" bounds are drawn red, lower ones blue.
struct LimitCurve {
    QString label;
    std::vector<double> x, y;
    bool upper = true;
};

struct StudySeries {
    QString label;                            // "" for a single series
    std::vector<double> x;                    // parameter value of each point
    std::vector<std::vector<double>> values;  // per point, the statistic of every sample
};

struct StudyChart {
    QString title, xLabel, yLabel;
    std::vector<StudySeries> series;
    std::vector<LimitCurve> limits;
    // Parameter values of runs that failed: red crosses along the foot of the chart, so a
    // missing point reads as missing, not as a gap in the line (label: the legend's words).
    std::vector<double> failedX;
    QString failedLabel;
};

// Draws the chart into plot (cleared first).
void drawStudyChart(QCustomPlot& plot, const StudyChart& chart);
bool saveStudyChart(const StudyChart& chart, const QString& pngPath, int width, int height,
                    QString* error);

struct StudyHistogram {
    QString title, xLabel;
    std::vector<double> values;
    int bins = 0;                    // 0: √n rounded, at least 5
    std::vector<LimitCurve> limits;  // drawn as vertical lines at limit.y.front()
};

void drawStudyHistogram(QCustomPlot& plot, const StudyHistogram& h);
bool saveStudyHistogram(const StudyHistogram& h, const QString& pngPath, int width, int height,
                        QString* error);

}  // namespace catenaria::ui
