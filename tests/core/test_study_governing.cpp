// The verdict of each pantograph of a study run (core/study/study_statistics: judgePantographs,
// from post::assessRun) and the governing pantograph of a study (governingPantograph): on a
// two-pantograph result whose trailing pantograph has σ above 0.3·Fm, that one fails, its ratio
// is σ / 0.3·Fm, and it governs; a pantograph that never crossed the window is not judged.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "model/reference_cases.hpp"
#include "post/verdict.hpp"
#include "study/study_statistics.hpp"

using namespace catenaria;

namespace {

post::ContactStatistics stats(double mean, double sigma, double loss = 0.0) {
    post::ContactStatistics s;
    s.mean = mean;
    s.sigma = sigma;
    s.statMax = mean + 3 * sigma;
    s.statMin = mean - 3 * sigma;
    s.max = mean + 2 * sigma;
    s.min = mean - 2 * sigma;
    s.lossPercent = loss;
    s.samples = 1000;
    return s;
}

}  // namespace

TEST_CASE("each pantograph of a run is judged as the verdict judges it", "[study][verdict]") {
    SimulationCase c = en50318Case(250.0);
    c.operation.speed = kmhToMs(280.0);  // not the reference case: the EN 50367 / TSI criteria
    dynamics::SimulationResult r;
    r.pantographs.resize(2);
    r.pantographs[0].totalStats = stats(118.0, 30.0);  // σ / 0.3·Fm = 0.847: passes
    r.pantographs[1].totalStats = stats(118.7, 42.5);  // σ 42.5 > 35.6 N: fails
    const auto j = study::judgePantographs(c, r);
    REQUIRE(j.size() == 2);
    const post::Verdict v = post::assessRun(c, r);
    int failedSecond = 0;
    for (const auto& k : v.checks)
        failedSecond += k.pantograph == 1 && !k.passed();
    REQUIRE(v.governing == 1);  // the run's own verdict names the same one
    CHECK(j[0].checksFailed == 0);
    CHECK(j[1].checksFailed == failedSecond);
    CHECK(j[1].checksFailed >= 1);
    // Fm,max(280) = 146.0 N: Fm / Fm,max = 0.81 < σ / 0.3·Fm, which is the worst.
    CHECK(j[0].worst == study::Statistic::Sigma);
    CHECK(j[0].worstRatio == Approx(30.0 / (0.3 * 118.0)));
    CHECK(j[1].worst == study::Statistic::Sigma);
    CHECK(j[1].worstRatio == Approx(42.5 / (0.3 * 118.7)));
    CHECK(j[1].worstRatio > 1.0);

    // The governing pantograph over the runs: the most failed checks, then the largest ratio;
    // a pantograph never judged (NaN) is skipped.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    using J = study::PantographJudgement;
    CHECK(study::governingPantograph({j[0], j[1]}) == 1);
    CHECK(study::governingPantograph(
              {J{0, 1.2, study::Statistic::Sigma}, J{0, 1.1, study::Statistic::Sigma}}) == 0);
    CHECK(study::governingPantograph(
              {J{1, 1.2, study::Statistic::Sigma}, J{2, 1.1, study::Statistic::Sigma}}) == 1);
    CHECK(study::governingPantograph(
              {J{0, nan, study::Statistic::Sigma}, J{0, nan, study::Statistic::Sigma}}) == -1);
    CHECK(study::governingPantograph({}) == -1);

    // A trailing pantograph that never reached the window is not judged.
    r.pantographs[1].totalStats = {};
    const auto k = study::judgePantographs(c, r);
    CHECK(std::isnan(k[1].worstRatio));
    CHECK(k[1].checksFailed == 0);
    CHECK(study::governingPantograph(k) == 0);
}

TEST_CASE("a large contact loss is the worst ratio when it is, and Fm − 3σ < 0 fails too",
          "[study][verdict]") {
    SimulationCase c = en50318Case(250.0);
    c.operation.speed = kmhToMs(280.0);
    dynamics::SimulationResult r;
    r.pantographs.resize(1);
    r.pantographs[0].totalStats = stats(100.0, 20.0, 0.68);  // NQ(280) = 0.2 %
    auto j = study::judgePantographs(c, r);
    CHECK(j[0].worst == study::Statistic::LossPercent);
    CHECK(j[0].worstRatio == Approx(0.68 / 0.2));
    CHECK(j[0].checksFailed == 1);
    // Fm − 3σ = −20 N and σ / 0.3·Fm = 1.33: both fail; σ's ratio (3σ / Fm = 1.2 for the
    // other) is the worst.
    r.pantographs[0].totalStats = stats(100.0, 40.0);
    j = study::judgePantographs(c, r);
    CHECK(j[0].checksFailed == 2);
    CHECK(j[0].worst == study::Statistic::Sigma);
    CHECK(j[0].worstRatio == Approx(40.0 / 30.0));
}
