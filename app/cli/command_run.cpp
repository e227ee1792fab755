// catenaria-cli run --case <name|file.json> [--out DIR] [--json]
// Runs any case and writes summary.json and CSV time series into DIR (default ./out/<case>).
#include <unistd.h>
#include <QDir>
#include <QJsonDocument>
#include <cstdio>

#include "cli/case_loading.hpp"
#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "db/result_export.hpp"
#include "dynamics/simulation.hpp"
#include "model/validation.hpp"

namespace catenaria::cli {

int commandRun(int argc, char** argv) {
    const Args a = parseArgs(argc, argv, 2, {"--json"}, {"--case", "--out", "--db"});
    if (!a.has("--case"))
        throw UsageError("run needs --case <name|file.json>");
    if (!a.positional.empty())
        throw UsageError("unexpected argument " + a.positional.front());
    const SimulationCase c = loadCase(a.option("--case"));
    const QString out = QString::fromStdString(a.option("--out", "out/" + c.name));
    const bool tty = isatty(STDERR_FILENO);
    const auto r = dynamics::runSimulation(c, [&](const dynamics::Progress& p) {
        if (tty)
            std::fprintf(stderr, "\r  %5.1f %%  x = %7.1f m  t = %6.2f s  wall %6.1f s",
                         100 * p.fraction, p.position, p.simulatedTime, p.wallSeconds);
        return true;
    });
    if (tty)
        std::fprintf(stderr, "\n");
    QString error;
    if (!db::writeRunOutputs(c, r, out, &error))
        throw RunError(error.toStdString());
    if (a.flag("--json")) {
        std::printf(
            "%s\n",
            QJsonDocument(db::summaryJson(c, r)).toJson(QJsonDocument::Indented).constData());
        return kExitOk;
    }
    std::printf("Case %s: %ld steps of %.4g ms, %d DOFs, %.2f s simulated in %.2f s (%s)\n",
                c.name.c_str(), r.steps, r.timeStep * 1e3, r.dofs, r.simulatedTime, r.wallSeconds,
                r.integratorDescription.c_str());
    for (std::size_t p = 0; p < r.pantographs.size(); ++p) {
        const auto& s = r.pantographs[p].totalStats;
        std::printf(
            "  pantograph %zu: Fm %.1f N, sigma %.1f N, Fm+3s %.1f, Fm-3s %.1f, max %.1f, min "
            "%.1f N, loss %.2f %%\n",
            p + 1, s.mean, s.sigma, s.statMax, s.statMin, s.max, s.min, s.lossPercent);
    }
    std::printf("  largest uplift at the evaluated supports: %.1f mm\n",
                r.maxUpliftAtEvaluatedSupports * 1e3);
    std::printf("Wrote %s/summary.json, contact_force.csv, motion.csv\n",
                qPrintable(QDir(out).path()));
    return kExitOk;
}

}  // namespace catenaria::cli
