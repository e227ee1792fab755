#include "statics/catenary_statics.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "linalg/sparse_factor.hpp"
#include "model/validation.hpp"

namespace catenaria::statics {

using fem::fullIndex;
using fem::Wire;

struct PrescribedSolver::Factor {
    linalg::SparseFactor f;
};

PrescribedSolver::PrescribedSolver(fem::SparseMatrix k, std::vector<int> unknown,
                                   std::vector<int> prescribed)
    : m_k(std::move(k)),
      m_unknown(std::move(unknown)),
      m_prescribed(std::move(prescribed)),
      m_factor(std::make_unique<Factor>()) {
    m_kup = fem::selectBlock(m_k, m_unknown, m_prescribed);
    if (!m_factor->f.factorize(fem::selectBlock(m_k, m_unknown, m_unknown)))
        throw RunError(
            "statics: the catenary's stiffness matrix is singular (is every wire held "
            "somewhere?).");
}

PrescribedSolver::~PrescribedSolver() = default;

fem::Vector PrescribedSolver::solve(const fem::Vector& f, const fem::Vector& prescribedValues,
                                    fem::Vector* reactions) const {
    fem::Vector y = fem::Vector::Zero(m_k.rows());
    for (std::size_t i = 0; i < m_prescribed.size(); ++i)
        y[m_prescribed[i]] = prescribedValues[static_cast<int>(i)];
    fem::Vector rhs(static_cast<int>(m_unknown.size()));
    for (std::size_t i = 0; i < m_unknown.size(); ++i)
        rhs[static_cast<int>(i)] = f[m_unknown[i]];
    rhs -= m_kup * prescribedValues;
    const fem::Vector yu = m_factor->f.solve(rhs);
    for (std::size_t i = 0; i < m_unknown.size(); ++i)
        y[m_unknown[i]] = yu[static_cast<int>(i)];
    if (reactions) {
        const fem::Vector ky = m_k * y;
        reactions->resize(static_cast<int>(m_prescribed.size()));
        for (std::size_t i = 0; i < m_prescribed.size(); ++i)
            (*reactions)[static_cast<int>(i)] = ky[m_prescribed[i]] - f[m_prescribed[i]];
    }
    return y;
}

fem::Vector solvePrescribed(const fem::SparseMatrix& k, const fem::Vector& f,
                            const std::vector<int>& unknown, const std::vector<int>& prescribed,
                            const fem::Vector& prescribedValues, fem::Vector* reactions) {
    return PrescribedSolver(k, unknown, prescribed).solve(f, prescribedValues, reactions);
}

namespace {

// A number for a message, never "nan" or "inf" (those read as a program error).
std::string fmt(double v, int prec = 3) {
    if (std::isnan(v))
        return "a value that is not a number";
    if (std::isinf(v))
        return v > 0 ? "an infinite value" : "a negative infinite value";
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(prec);
    s << v;
    return s.str();
}

}  // namespace

int dropperUpperIndex(const fem::CatenaryMesh& mesh, const fem::MeshDropper& d) {
    return mesh.fullIndex(d.node, d.stitchSupport >= 0 ? Wire::Stitch : Wire::Messenger, false);
}

std::string dropperName(const std::string& where, const fem::MeshDropper& d) {
    if (d.stitchSupport >= 0)
        return where + ", support " + std::to_string(d.stitchSupport + 1) + ", stitch dropper " +
               std::to_string(d.index + 1);
    return where + ", span " + std::to_string(d.span + 1) + ", dropper " +
           std::to_string(d.index + 1);
}

fem::CatenaryDesign designCatenary(const fem::CatenaryMesh& mesh, const std::string& where,
                                   DesignRule rule) {
    const Catenary& cat = mesh.catenary();
    const auto& drops = mesh.droppers();
    const auto& sn = mesh.supportNodes();
    const int nNodes = mesh.nodeCount();

    fem::CatenaryDesign design;
    design.droppers.resize(drops.size());
    for (std::size_t i = 0; i < drops.size(); ++i) {
        auto& dd = design.droppers[i];
        dd.length = 0.5 * cat.support(drops[i].span).encumbrance;  // first guess
        dd.mass = drops[i].type.linearMass * dd.length;
    }

    // Prescribed and unknown DOFs of each single-wire problem.
    std::vector<char> isDropperNode(nNodes, 0), isFixedNode(nNodes, 0), isSupportNode(nNodes, 0);
    std::vector<double> dropperHeight(nNodes, 0.0);  // m, designed contact-wire height there
    for (const auto& d : drops) {
        isDropperNode[d.node] = 1;
        dropperHeight[d.node] = d.designHeight;
    }
    for (int n : mesh.fixedNodes())
        isFixedNode[n] = 1;
    for (int n : sn)
        isSupportNode[n] = 1;
    std::vector<int> cwUnknown, cwPrescribed, mwUnknown, mwPrescribed;
    fem::Vector cwValues, mwValues;
    std::vector<double> cwv, mwv;
    for (int n = 0; n < nNodes; ++n) {
        cwUnknown.push_back(fullIndex(n, Wire::Contact, true));
        mwUnknown.push_back(fullIndex(n, Wire::Messenger, true));
        if (isDropperNode[n] || isFixedNode[n]) {
            cwPrescribed.push_back(fullIndex(n, Wire::Contact, false));
            cwv.push_back(isDropperNode[n] ? dropperHeight[n]
                                           : mesh.designContactHeight(mesh.x(n)));
        } else {
            cwUnknown.push_back(fullIndex(n, Wire::Contact, false));
        }
        if (isSupportNode[n] || isFixedNode[n]) {
            mwPrescribed.push_back(fullIndex(n, Wire::Messenger, false));
            double h = 0.0;
            if (isSupportNode[n]) {
                for (std::size_t s = 0; s < sn.size(); ++s)
                    if (sn[s] == n)
                        h = mesh.messengerSupportHeight(static_cast<int>(s));
            } else {  // an anchor beyond the end support
                const bool first = n == 0;
                const int s = first ? 0 : static_cast<int>(sn.size()) - 1;
                h = mesh.messengerSupportHeight(s) + cat.anchorMessengerRise;
            }
            mwv.push_back(h);
        } else {
            mwUnknown.push_back(fullIndex(n, Wire::Messenger, false));
        }
    }
    // Stitch wires belong to the messenger's problem (they hang from it).
    for (int full : mesh.freeToFull())
        if (full >= 4 * nNodes)
            mwUnknown.push_back(full);
    cwValues = Eigen::Map<fem::Vector>(cwv.data(), static_cast<int>(cwv.size()));
    mwValues = Eigen::Map<fem::Vector>(mwv.data(), static_cast<int>(mwv.size()));

    fem::Vector cwState, mwState, cwReact, mwReact;
    // Each wire's stiffness does not depend on the droppers' lengths: assembled and factorized
    // once; the rounds change only the loads (the droppers' weights and preloads).
    fem::AssemblyTerms cwTerms{true, false, false, false, false, false};
    fem::AssemblyTerms mwTerms{false, true, false, false, true, false};
    const PrescribedSolver cwSolver(fem::assembleCatenary(mesh, design, cwTerms).fullStiffness,
                                    cwUnknown, cwPrescribed);
    const PrescribedSolver mwSolver(fem::assembleCatenary(mesh, design, mwTerms).fullStiffness,
                                    mwUnknown, mwPrescribed);
    cwTerms.stiffness = mwTerms.stiffness = false;
    for (int round = 0; round < 20; ++round) {
        // 1. Contact wire held at the droppers: reactions = preloads.
        const auto cwm = fem::assembleCatenary(mesh, design, cwTerms);
        cwState = cwSolver.solve(cwm.fullLoad, cwValues, &cwReact);
        // 2. Messenger held at the supports, loaded by the preloads.
        auto mwm = fem::assembleCatenary(mesh, design, mwTerms);
        std::size_t pi = 0;
        for (std::size_t i = 0; i < drops.size(); ++i) {
            while (cwPrescribed[pi] != fullIndex(drops[i].node, Wire::Contact, false))
                ++pi;
            design.droppers[i].preload = cwReact[static_cast<int>(pi)];
            mwm.fullLoad[dropperUpperIndex(mesh, drops[i])] -= design.droppers[i].preload;
        }
        mwState = mwSolver.solve(mwm.fullLoad, mwValues, &mwReact);
        // 3. Lengths.
        double change = 0.0;
        for (std::size_t i = 0; i < drops.size(); ++i) {
            const auto& d = drops[i];
            auto& dd = design.droppers[i];
            const auto notFinite = [&] {
                return InputError(dropperName(where, d) +
                                  ": the statics cannot be solved there (its forces are not "
                                  "finite numbers); check the line's tensions, masses and "
                                  "stiffnesses for values of extreme size.");
            };
            if (!std::isfinite(dd.preload))
                throw notFinite();
            if (!(dd.preload > 0.0) && rule == DesignRule::TensionOnly)
                throw InputError(dropperName(where, d) +
                                 ": the design needs a compressive "
                                 "dropper force (" +
                                 fmt(dd.preload, 1) +
                                 " N) to hold the contact wire at its designed height; check "
                                 "the pre-sag and the dropper positions.");
            dd.geometricLength = mwState[dropperUpperIndex(mesh, d)] -
                                 cwState[fullIndex(d.node, Wire::Contact, false)];
            if (!std::isfinite(dd.geometricLength))
                throw notFinite();
            if (!(dd.geometricLength > 0.05))
                throw InputError(dropperName(where, d) + ": the messenger hangs " +
                                 fmt(dd.geometricLength) +
                                 " m above the contact wire there; "
                                 "increase the encumbrance.");
            double length = dd.geometricLength;
            for (int it = 0; it < 5; ++it) {
                dd.stiffness = d.type.stiffnessFor(length);
                length = dd.geometricLength - dd.preload / dd.stiffness;
            }
            change = std::max(change, std::abs(length - dd.length));
            dd.length = length;
            dd.mass = d.type.linearMass * length;
        }
        if (change < 1e-10)
            break;
    }

    // Support data.
    design.messengerReaction.assign(sn.size(), 0.0);
    design.messengerSpringRest.assign(sn.size(), std::numeric_limits<double>::quiet_NaN());
    design.contactSupportHeight.assign(sn.size(), 0.0);
    for (std::size_t s = 0; s < sn.size(); ++s) {
        const int mwDof = fullIndex(sn[s], Wire::Messenger, false);
        for (std::size_t p = 0; p < mwPrescribed.size(); ++p)
            if (mwPrescribed[p] == mwDof)
                design.messengerReaction[s] = mwReact[static_cast<int>(p)];
        const Support& sup = cat.support(s);
        const bool endFixed = cat.ends == LineEnd::Fixed && (s == 0 || s + 1 == sn.size());
        if (!sup.messengerSupport.fixed && !endFixed)
            design.messengerSpringRest[s] =
                mwState[mwDof] + design.messengerReaction[s] / sup.messengerSupport.stiffness;
        design.contactSupportHeight[s] = cwState[fullIndex(sn[s], Wire::Contact, false)];
    }
    design.staticState = fem::Vector::Zero(mesh.fullDofCount());
    for (int n = 0; n < nNodes; ++n) {
        for (int slot = 0; slot < 4; ++slot) {
            const int i = 4 * n + slot;
            design.staticState[i] = slot < 2 ? cwState[i] : mwState[i];
        }
        for (bool rot : {false, true}) {  // stitch wires (at a clamp: the messenger's w)
            design.staticState[4 * nNodes + 2 * n + (rot ? 1 : 0)] =
                mwState[mesh.fullIndex(n, Wire::Stitch, rot)];
        }
    }
    return design;
}

std::vector<dynamics::NonlinearElement> dropperElements(const fem::CatenaryMesh& mesh,
                                                        const fem::CatenaryDesign& design,
                                                        int offset, int firstKey) {
    std::vector<dynamics::NonlinearElement> out;
    for (std::size_t d = 0; d < mesh.droppers().size(); ++d) {
        const auto& md = mesh.droppers()[d];
        dynamics::NonlinearElement e;
        const int mw =
            mesh.dof(md.node, md.stitchSupport >= 0 ? Wire::Stitch : Wire::Messenger, false);
        const int cw = mesh.dof(md.node, Wire::Contact, false);
        if (mw >= 0)
            e.b.index.push_back(offset + mw), e.b.value.push_back(1.0);
        if (cw >= 0)
            e.b.index.push_back(offset + cw), e.b.value.push_back(-1.0);
        // A slack dropper's law offset is k·(geometric − unstretched) < 0: it carries nothing
        // until the slack is taken up (System adds the load that balances its linear bar).
        const auto& dd = design.droppers[d];
        e.law = {dynamics::LawKind::Dropper, dd.stiffness, dd.preload - dd.stiffness * dd.slack};
        e.cacheKey = firstKey + static_cast<int>(d);
        out.push_back(std::move(e));
    }
    return out;
}

StaticCheck checkAssembledStatics(const fem::CatenaryMesh& mesh,
                                  const fem::CatenaryDesign& design) {
    fem::AssemblyTerms terms;
    terms.dynamicMatrices = false;
    const auto m = fem::assembleCatenary(mesh, design, terms);
    std::vector<int> prescribed;
    std::vector<char> isFree(mesh.fullDofCount(), 0);
    for (int i : m.freeToFull)
        isFree[i] = 1;
    std::vector<double> vals;
    for (int i = 0; i < mesh.fullDofCount(); ++i)
        if (!isFree[i]) {
            prescribed.push_back(i);
            vals.push_back(design.staticState[i]);
        }
    const fem::Vector pv = Eigen::Map<fem::Vector>(vals.data(), static_cast<int>(vals.size()));
    StaticCheck out;
    out.solvedState =
        solvePrescribed(m.fullStiffness, m.fullLoad, m.freeToFull, prescribed, pv, nullptr);
    out.maxStateError = (out.solvedState - design.staticState).lpNorm<Eigen::Infinity>();
    for (const auto& d : mesh.droppers())
        out.maxHeightError = std::max(
            out.maxHeightError,
            std::abs(out.solvedState[fullIndex(d.node, Wire::Contact, false)] - d.designHeight));
    return out;
}

}  // namespace catenaria::statics
