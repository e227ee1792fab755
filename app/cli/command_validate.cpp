// catenaria-cli validate en50318-2002 [--speed 250|300] [--integrator implicit|explicit] [--json]
// Runs the EN 50318:2002 reference case under its modelling rules and prints every quantity
// with its value, the accepted range and the verdict, and the code-to-code comparison.
// Exits 0 only when every quantity is inside its range.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>

#include "cli/cli_args.hpp"
#include "cli/commands.hpp"
#include "dynamics/simulation.hpp"
#include "model/reference_cases.hpp"
#include "post/en50318_check.hpp"

namespace catenaria::cli {

int commandValidate(int argc, char** argv) {
    const Args a = parseArgs(argc, argv, 2, {"--json"},
                             {"--speed", "--integrator", "--element", "--step", "--db"});
    if (a.positional.size() != 1 || a.positional[0] != "en50318-2002")
        throw UsageError("validate needs the reference name: validate en50318-2002");
    std::vector<double> speeds = {250.0, 300.0};
    if (a.has("--speed")) {
        const double s = parseNumber(a.option("--speed"), "--speed");
        if (s != 250.0 && s != 300.0)
            throw UsageError("--speed must be 250 or 300");
        speeds = {s};
    }
    std::vector<Integrator> integrators = {Integrator::Implicit, Integrator::Explicit};
    if (a.has("--integrator")) {
        const std::string i = a.option("--integrator");
        if (i == "implicit")
            integrators = {Integrator::Implicit};
        else if (i == "explicit")
            integrators = {Integrator::Explicit};
        else
            throw UsageError("--integrator must be implicit or explicit");
    }
    const bool json = a.flag("--json");
    bool allPass = true;
    QJsonArray cases;
    for (double speed : speeds)
        for (Integrator integ : integrators) {
            SimulationCase c = en50318Case(speed);
            c.solver.integrator = integ;
            if (a.has("--element"))
                c.solver.maxElementLength = parseNumber(a.option("--element"), "--element");
            if (integ == Integrator::Explicit)
                c.solver.timeStep = 0.0;  // 0.9 × stable limit
            if (a.has("--step"))
                c.solver.timeStep = parseNumber(a.option("--step"), "--step");
            c.solver.snapshotRate = 0.0;
            const auto r = dynamics::runSimulation(c);
            const auto metrics = post::en50318Metrics(r, speed);
            const char* iname = integ == Integrator::Implicit ? "implicit" : "explicit";
            QJsonArray jm;
            bool pass = true;
            for (const auto& m : metrics) {
                pass &= m.pass;
                jm.append(QJsonObject{{"name", QString::fromStdString(m.name)},
                                      {"value", m.value},
                                      {"min", m.min},
                                      {"max", m.max},
                                      {"pass", m.pass},
                                      {"reference", m.reference},
                                      {"tolerance", m.tolerance},
                                      {"agrees", m.agrees}});
            }
            allPass &= pass;
            cases.append(
                QJsonObject{{"speed_kmh", speed},
                            {"integrator", iname},
                            {"integrator_detail", QString::fromStdString(r.integratorDescription)},
                            {"element_m", c.solver.maxElementLength},
                            {"time_step_s", r.timeStep},
                            {"wall_s", r.wallSeconds},
                            {"simulated_s", r.simulatedTime},
                            {"dofs", r.dofs},
                            {"steps", static_cast<double>(r.steps)},
                            {"pass", pass},
                            {"metrics", jm}});
            if (json)
                continue;
            std::printf("EN 50318:2002 at %.0f km/h, %s (%s)\n", speed, iname,
                        r.integratorDescription.c_str());
            std::printf(
                "  %d DOFs, element %.3g m, step %.4g ms, %ld steps, %.2f s simulated in "
                "%.2f s (%.1fx real time)\n",
                r.dofs, c.solver.maxElementLength, r.timeStep * 1e3, r.steps, r.simulatedTime,
                r.wallSeconds, r.simulatedTime / r.wallSeconds);
            std::printf("  %-13s %10s %18s %8s %16s %8s\n", "quantity", "value", "range", "verdict",
                        "code-to-code", "agrees");
            for (const auto& m : metrics)
                std::printf("  %-13s %10.2f %8.1f … %-7.1f %8s %9.2f ± %-5.2f %6s\n",
                            m.name.c_str(), m.value, m.min, m.max, m.pass ? "pass" : "FAIL",
                            m.reference, m.tolerance, m.agrees ? "yes" : "NO");
            std::printf("\n");
        }
    QJsonArray tags;
    for (const auto& t : en50318Case(250.0).provenance)
        tags.append(QJsonObject{{"item", QString::fromStdString(t.item)},
                                {"value", QString::fromStdString(t.value)},
                                {"tag", QString::fromStdString(t.tag)}});
    if (json) {
        const QJsonObject o{{"pass", allPass}, {"cases", cases}, {"tagged_values", tags}};
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Indented).constData());
    } else {
        std::printf(
            "Tagged values used (C confirmed, S one source, B 2015 benchmark, P chosen, A "
            "assumption):\n");
        for (const auto& t : en50318Case(250.0).provenance)
            std::printf("  [%s] %s: %s\n", t.tag.c_str(), t.item.c_str(), t.value.c_str());
        std::printf("\nVerdict: %s\n", allPass ? "all quantities inside the EN 50318 ranges"
                                               : "some quantities outside the EN 50318 ranges");
    }
    return allPass ? kExitOk : kExitRunFailed;
}

}  // namespace catenaria::cli
