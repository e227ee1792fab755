// catenaria-cli bench [--json]
// Real-time factor (simulated time / wall time, one core) of the EN 50318 300 km/h reference
// run per integrator at converged settings (docs/convergence.md), with DOFs and steps.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "dynamics/simulation.hpp"
#include "model/reference_cases.hpp"

namespace catenaria::cli {
namespace {

struct BenchRun {
    const char* label;
    Integrator integrator;
    double element, step;  // step 0: 0.9 × the explicit stable limit
};

}  // namespace

int commandBench(int argc, char** argv) {
    const Args a = parseArgs(argc, argv, 2, {"--json"}, {"--db"});
    if (!a.positional.empty())
        throw UsageError("unexpected argument " + a.positional.front());
    const BenchRun runs[] = {
        {"implicit, converged (0.5 m, 0.5 ms)", Integrator::Implicit, 0.5, 5e-4},
        {"implicit, code-to-code grid (0.25 m, 0.5 ms)", Integrator::Implicit, 0.25, 5e-4},
        {"explicit, converged (0.25 m, 0.9 x stable step)", Integrator::Explicit, 0.25, 0.0},
    };
    QJsonArray out;
    if (!a.flag("--json"))
        std::printf(
            "EN 50318:2002 reference run at 300 km/h, one core:\n  %-50s %7s %7s %9s %8s %9s %8s\n",
            "settings", "DOFs", "steps", "step ms", "wall s", "sim s", "x real");
    for (const auto& b : runs) {
        SimulationCase c = en50318Case(300.0);
        c.solver.integrator = b.integrator;
        c.solver.maxElementLength = b.element;
        c.solver.timeStep = b.step;
        c.solver.snapshotRate = 0.0;
        const auto r = dynamics::runSimulation(c);
        const double rtf = r.simulatedTime / r.wallSeconds;
        out.append(QJsonObject{
            {"settings", b.label},
            {"integrator", b.integrator == Integrator::Implicit ? "implicit" : "explicit"},
            {"detail", QString::fromStdString(r.integratorDescription)},
            {"element_m", b.element},
            {"time_step_s", r.timeStep},
            {"dofs", r.dofs},
            {"steps", static_cast<double>(r.steps)},
            {"wall_s", r.wallSeconds},
            {"simulated_s", r.simulatedTime},
            {"real_time_factor", rtf},
            {"sigma_N", r.pantographs[0].totalStats.sigma}});
        if (!a.flag("--json"))
            std::printf("  %-50s %7d %7ld %9.4f %8.3f %9.3f %8.1f\n", b.label, r.dofs, r.steps,
                        r.timeStep * 1e3, r.wallSeconds, r.simulatedTime, rtf);
    }
    if (a.flag("--json"))
        std::printf("%s\n", QJsonDocument(QJsonObject{{"reference_runs", out}})
                                .toJson(QJsonDocument::Indented)
                                .constData());
    return kExitOk;
}

}  // namespace catenaria::cli
