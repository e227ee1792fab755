#include "ui/results/verdict_text.hpp"
#include "ui/language.hpp"

#include <QCoreApplication>
#include <cmath>

namespace catenaria::ui {
namespace {

QString unitOf(post::Quantity q) {
    switch (q) {
        case post::Quantity::Uplift:
            return QStringLiteral("mm");
        case post::Quantity::ContactLoss:
            return QStringLiteral("%");
        default:
            return QStringLiteral("N");
    }
}

// Limits are quoted to one decimal (forces, uplift) or as given (percentages).
QString bound(post::Quantity q, double v) {
    const int digits = v == std::round(v) ? 0 : 1;
    return localNumber(v, digits) + " " + unitOf(q);
}

}  // namespace

QString quantityName(post::Quantity q) {
    switch (q) {
        case post::Quantity::MeanForce:
            return QCoreApplication::translate("Verdict", "mean contact force Fm [N]");
        case post::Quantity::StandardDeviation:
            return QCoreApplication::translate("Verdict", "standard deviation σ [N]");
        case post::Quantity::StatisticalMaximum:
            return QCoreApplication::translate("Verdict", "statistical maximum Fm + 3σ [N]");
        case post::Quantity::StatisticalMinimum:
            return QCoreApplication::translate("Verdict", "statistical minimum Fm − 3σ [N]");
        case post::Quantity::MaximumForce:
            return QCoreApplication::translate("Verdict", "actual maximum force [N]");
        case post::Quantity::MinimumForce:
            return QCoreApplication::translate("Verdict", "actual minimum force [N]");
        case post::Quantity::Uplift:
            return QCoreApplication::translate("Verdict",
                                               "largest uplift at the evaluated supports [mm]");
        case post::Quantity::ContactLoss:
            return QCoreApplication::translate("Verdict", "loss of contact [%]");
    }
    return {};
}

QString quantityValue(post::Quantity q, double value) {
    switch (q) {
        case post::Quantity::Uplift:
            return localNumber(value, 1);
        case post::Quantity::ContactLoss:
            return localNumber(value, 3);
        default:
            return localNumber(value, 2);
    }
}

QString pantographLabel(int pantograph) {
    return pantograph < 0 ? QCoreApplication::translate("Verdict", "all")
                          : QString::number(pantograph + 1);
}

QString criterionText(const post::Check& c, double v) {
    const bool high = v > 200.0;
    switch (c.basis) {
        case post::Basis::En50318Range:
            if (c.lower == c.upper)
                return QCoreApplication::translate("Verdict",
                                                   "EN 50318:2002 accepted value at %1 km/h: %2")
                    .arg(localNumber(v, 0))
                    .arg(bound(c.quantity, c.upper));
            return QCoreApplication::translate("Verdict",
                                               "EN 50318:2002 accepted range at %1 km/h: %2 to %3")
                .arg(localNumber(v, 0))
                .arg(bound(c.quantity, c.lower), bound(c.quantity, c.upper));
        case post::Basis::En50367MeanForceMax:
            return (high ? QCoreApplication::translate(
                               "Verdict",
                               "EN 50367 / TSI, AC line above 200 km/h: Fm ≤ 0.00097·v² + 70 = %1")
                         : QCoreApplication::translate(
                               "Verdict",
                               "EN 50367 / TSI, AC line up to 200 km/h: Fm ≤ 0.00047·v² + 90 = %1"))
                .arg(bound(c.quantity, c.upper));
        case post::Basis::TsiSigma:
            return QCoreApplication::translate("Verdict", "TSI Energy 4.2.12: σ ≤ 0.3·Fm = %1")
                .arg(bound(c.quantity, c.upper));
        case post::Basis::En50367StatMin:
            return QCoreApplication::translate("Verdict", "EN 50367: Fm − 3σ > 0 N (contact kept)");
        case post::Basis::TsiArcing:
            return QCoreApplication::translate(
                       "Verdict",
                       "TSI Energy 4.2.12 arcing limit NQ (AC), applied to the loss of "
                       "contact: ≤ %1")
                .arg(bound(c.quantity, c.upper));
        case post::Basis::TsiUpliftSpace:
            return QCoreApplication::translate(
                       "Verdict",
                       "TSI Energy 4.2.12: 2·S0 within the space for the steady arm, S0 ≤ %1")
                .arg(bound(c.quantity, c.upper));
    }
    return {};
}

QString outcomeWord(post::Outcome o) {
    return o == post::Outcome::Pass ? QCoreApplication::translate("Verdict", "✔ pass")
                                    : QCoreApplication::translate("Verdict", "✘ FAIL");
}

QString outcomeMark(post::Outcome o) {
    return o == post::Outcome::Pass ? QStringLiteral("✔") : QStringLiteral("✘");
}

QColor outcomeColour(post::Outcome o) {
    return o == post::Outcome::Pass ? QColor(200, 235, 200) : QColor(245, 190, 190);
}

QString reportedNote(const post::Reported& r) {
    if (r.quantity == post::Quantity::Uplift)
        return QCoreApplication::translate(
                   "Verdict",
                   "not judged: the line must leave 2·S0 = %1 mm for the steady arm to rise (TSI "
                   "Energy 4.2.12); compare with its design")
            .arg(localNumber(2.0 * r.value, 1));
    return QCoreApplication::translate(
        "Verdict", "no criterion outside the EN 50318 reference case; reported as computed");
}

namespace {

// " Not judged, as it never crossed the evaluation window: pantograph 2." or empty.
QString notEvaluatedText(const post::Verdict& v) {
    if (v.notEvaluated.empty())
        return {};
    QStringList numbers;
    for (int p : v.notEvaluated)
        numbers << QString::number(p + 1);
    return " " + QCoreApplication::translate("Verdict",
                                             "Not judged, as it never crossed the evaluation "
                                             "window: pantograph %1.")
                     .arg(numbers.join(", "));
}

}  // namespace

QString verdictSummary(const post::Verdict& v) {
    const int n = static_cast<int>(v.checks.size());
    const QString basis =
        v.en50318Reference
            ? QCoreApplication::translate("Verdict",
                                          "EN 50318:2002 reference case: its accepted ranges and "
                                          "the EN 50367 / TSI criteria")
            : QCoreApplication::translate("Verdict", "EN 50367 / TSI criteria (AC line)");
    if (v.passed())
        return QCoreApplication::translate("Verdict", "Verdict: all %1 checks pass (%2).")
                   .arg(n)
                   .arg(basis) +
               notEvaluatedText(v);
    return QCoreApplication::translate("Verdict", "Verdict: %1 of %2 checks FAIL (%3).")
               .arg(v.failures())
               .arg(n)
               .arg(basis) +
           notEvaluatedText(v);
}

}  // namespace catenaria::ui
