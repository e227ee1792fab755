#include "statics/as_built_statics.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "model/validation.hpp"

namespace catenaria::statics {

namespace {

using fem::Wire;

int contactIndex(const fem::MeshDropper& d) {
    return fem::fullIndex(d.node, Wire::Contact, false);
}

}  // namespace

AsBuiltStatics solveAsBuilt(const fem::CatenaryMesh& mesh, const fem::CatenaryDesign& drawing,
                            const std::string& where) {
    const auto& drops = mesh.droppers();
    AsBuiltStatics out;
    out.design = drawing;
    for (std::size_t i = 0; i < drops.size(); ++i) {
        auto& dd = out.design.droppers[i];
        if (drops[i].cutLength) {
            dd.length = *drops[i].cutLength;
            dd.stiffness = drops[i].type.stiffnessFor(dd.length);
            dd.mass = drops[i].type.linearMass * dd.length;
        }
        dd.slack = 0.0;
    }

    // Wires, springs and masses; the droppers' bars are added per active set below.
    fem::AssemblyTerms terms;
    terms.droppers = false;
    terms.dynamicMatrices = false;
    const fem::CatenaryMatrices base = fem::assembleCatenary(mesh, out.design, terms);
    const int nFull = mesh.fullDofCount();
    std::vector<char> isFree(static_cast<std::size_t>(nFull), 0);
    for (int i : base.freeToFull)
        isFree[static_cast<std::size_t>(i)] = 1;
    std::vector<int> prescribed;
    std::vector<double> values;
    for (int i = 0; i < nFull; ++i)
        if (!isFree[static_cast<std::size_t>(i)]) {
            prescribed.push_back(i);
            values.push_back(drawing.staticState[i]);
        }
    const fem::Vector pv =
        Eigen::Map<const fem::Vector>(values.data(), static_cast<int>(values.size()));

    std::vector<char> taut(drops.size(), 1);
    std::set<std::vector<char>> seen;
    fem::Vector y, reactions;
    fem::SparseMatrix k;
    fem::Vector f;
    for (int round = 1;; ++round) {
        std::vector<Eigen::Triplet<double>> t;
        f = base.fullLoad;
        for (std::size_t i = 0; i < drops.size(); ++i) {
            if (!taut[i])
                continue;
            const auto& dd = out.design.droppers[i];
            const int cw = contactIndex(drops[i]), up = dropperUpperIndex(mesh, drops[i]);
            t.emplace_back(cw, cw, dd.stiffness);
            t.emplace_back(up, up, dd.stiffness);
            t.emplace_back(cw, up, -dd.stiffness);
            t.emplace_back(up, cw, -dd.stiffness);
            f[up] += dd.stiffness * dd.length;  // T = k (b·y − L): k·L·b on the load side
            f[cw] -= dd.stiffness * dd.length;
        }
        fem::SparseMatrix bars(nFull, nFull);
        bars.setFromTriplets(t.begin(), t.end());
        k = base.fullStiffness + bars;
        try {
            y = solvePrescribed(k, f, base.freeToFull, prescribed, pv, &reactions);
        } catch (const RunError&) {
            throw RunError(where +
                           ": the as-built line has no static equilibrium: with the droppers "
                           "that are slack a wire is held by nothing; check the cut lengths.");
        }
        if (!y.allFinite())
            throw RunError(where +
                           ": the as-built statics gave heights that are not finite numbers; "
                           "check the cut lengths and the line's tensions.");
        std::vector<char> next(drops.size(), 0);
        for (std::size_t i = 0; i < drops.size(); ++i) {
            const double geometric =
                y[dropperUpperIndex(mesh, drops[i])] - y[contactIndex(drops[i])];
            next[i] = geometric > out.design.droppers[i].length ? 1 : 0;
        }
        out.check.activeSetRounds = round;
        if (next == taut)
            break;
        if (!seen.insert(taut).second || round >= 200)
            throw RunError(where +
                           ": the as-built statics found no equilibrium (the set of slack "
                           "droppers does not settle); check the cut lengths.");
        taut = std::move(next);
    }

    // Equilibrium check on the free DOFs: ‖K y − f‖ / ‖f‖.
    const fem::Vector r = k * y - f;
    double rr = 0.0, ff = 0.0;
    for (int i : base.freeToFull) {
        rr += r[i] * r[i];
        ff += f[i] * f[i];
    }
    out.check.residual = ff > 0.0 ? std::sqrt(rr / ff) : std::sqrt(rr);
    if (!(out.check.residual < 1e-9))
        throw RunError(where +
                       ": the as-built statics did not reach equilibrium (relative residual " +
                       std::to_string(out.check.residual) + "); check the cut lengths.");

    // The droppers as hung.
    out.check.asBuilt = true;
    for (std::size_t i = 0; i < drops.size(); ++i) {
        auto& dd = out.design.droppers[i];
        dd.geometricLength = y[dropperUpperIndex(mesh, drops[i])] - y[contactIndex(drops[i])];
        dd.preload = taut[i] ? dd.stiffness * (dd.geometricLength - dd.length) : 0.0;
        dd.slack = taut[i] ? 0.0 : dd.length - dd.geometricLength;
        if (!taut[i]) {
            ++out.check.slackDroppers;
            out.check.largestSlack = std::max(out.check.largestSlack, dd.slack);
        }
        out.check.maxHeightError = std::max(
            out.check.maxHeightError, std::abs(y[contactIndex(drops[i])] - drops[i].designHeight));
    }
    // Messenger reactions at the supports: a fixed support's from K y − f, a spring's k (rest − y).
    const auto& sn = mesh.supportNodes();
    for (std::size_t s = 0; s < sn.size(); ++s) {
        const int mw = fem::fullIndex(sn[s], Wire::Messenger, false);
        const double rest = out.design.messengerSpringRest[s];
        if (!std::isnan(rest)) {
            out.design.messengerReaction[s] =
                mesh.catenary().support(s).messengerSupport.stiffness * (rest - y[mw]);
            continue;
        }
        const auto p = std::lower_bound(prescribed.begin(), prescribed.end(), mw);
        if (p != prescribed.end() && *p == mw)
            out.design.messengerReaction[s] = reactions[static_cast<int>(p - prescribed.begin())];
    }
    out.design.staticState = y;
    out.check.solvedState = y;
    out.check.maxStateError = (y - drawing.staticState).lpNorm<Eigen::Infinity>();
    return out;
}

}  // namespace catenaria::statics
