#include "fem/catenary_assembly.hpp"

#include <algorithm>
#include <cmath>

#include "fem/beam_element.hpp"
#include "model/simulation_case.hpp"

namespace catenaria::fem {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// m == nullptr: no mass matrices (the statics), the weight still enters the load.
// k == nullptr: no stiffness matrix (the loads only).
void addBeam(const CatenaryMesh& mesh, Wire wire, const CatenaryWire& w, Triplets* k, Triplets* m,
             Vector& lumped, Vector& load, int first = 0, int last = -1) {
    if (last < 0)
        last = mesh.nodeCount() - 1;
    if (k)
        k->reserve(k->size() + 16 * static_cast<std::size_t>(std::max(0, last - first)));
    if (m)
        m->reserve(m->size() + 16 * static_cast<std::size_t>(std::max(0, last - first)));
    for (int e = first; e < last; ++e) {
        const double h = mesh.elementLength(e);
        const Matrix4 ke =
            k ? Matrix4(bendingStiffness(w.type.ei, h) + geometricStiffness(w.tension, h))
              : Matrix4::Zero();
        const Matrix4 me = m ? consistentMass(w.type.linearMass, h) : Matrix4::Zero();
        const Vector4 ml = lumpedMass(w.type.linearMass, h);
        const Vector4 fe = uniformLoad(-w.type.linearMass * kGravity, h);
        const int idx[4] = {mesh.fullIndex(e, wire, false), mesh.fullIndex(e, wire, true),
                            mesh.fullIndex(e + 1, wire, false), mesh.fullIndex(e + 1, wire, true)};
        for (int i = 0; i < 4; ++i) {
            for (int j = 0; j < 4; ++j) {
                if (k)
                    k->emplace_back(idx[i], idx[j], ke(i, j));
                if (m)
                    m->emplace_back(idx[i], idx[j], me(i, j));
            }
            lumped[idx[i]] += ml[i];
            load[idx[i]] += fe[i];
        }
    }
}

// A point mass on a translational DOF: mass matrices and its weight.
void addPointMass(int dof, double mass, Triplets* m, Vector& lumped, Vector& load) {
    if (mass == 0.0)
        return;
    if (m)
        m->emplace_back(dof, dof, mass);
    lumped[dof] += mass;
    load[dof] -= mass * kGravity;
}

}  // namespace

CatenaryMatrices assembleCatenary(const CatenaryMesh& mesh, const CatenaryDesign& design,
                                  AssemblyTerms terms) {
    const Catenary& cat = mesh.catenary();
    const int nFull = mesh.fullDofCount();
    Triplets ktStore, mtStore;
    Triplets* kt = terms.stiffness ? &ktStore : nullptr;
    Triplets* mt = terms.dynamicMatrices ? &mtStore : nullptr;
    Vector lumped = Vector::Zero(nFull), load = Vector::Zero(nFull);

    if (terms.contactWire)
        addBeam(mesh, Wire::Contact, cat.contactWire, kt, mt, lumped, load);
    if (terms.messengerWire)
        addBeam(mesh, Wire::Messenger, cat.messengerWire, kt, mt, lumped, load);
    // Stitch wires: tensioned beams between their clamps (pinned to the messenger there).
    if (terms.stitchWires)
        for (const auto& sw : mesh.stitchWires())
            addBeam(mesh, Wire::Stitch, CatenaryWire{sw.wire->type, sw.wire->tension}, kt, mt,
                    lumped, load, sw.firstNode, sw.lastNode);

    // Droppers (linear bar k·bbᵀ, b = e_mw − e_cw) with clamps and half the dropper mass on
    // each wire; the unstretched length enters the loads: f += k·L0·b.
    const auto& drops = mesh.droppers();
    for (std::size_t i = 0; i < drops.size(); ++i) {
        const MeshDropper& d = drops[i];
        const bool stitched = d.stitchSupport >= 0;
        const int cw = fullIndex(d.node, Wire::Contact, false);
        const int mw = mesh.fullIndex(d.node, stitched ? Wire::Stitch : Wire::Messenger, false);
        const DropperDesign* dd = i < design.droppers.size() ? &design.droppers[i] : nullptr;
        const double half = dd ? 0.5 * dd->mass : 0.0;
        if (terms.contactWire)
            addPointMass(cw, d.type.clampMassContact + half, mt, lumped, load);
        if (stitched ? terms.stitchWires : terms.messengerWire)
            addPointMass(mw, d.type.clampMassMessenger + half, mt, lumped, load);
        if (terms.droppers && dd) {
            const double k = dd->stiffness;
            if (kt) {
                kt->emplace_back(cw, cw, k);
                kt->emplace_back(mw, mw, k);
                kt->emplace_back(cw, mw, -k);
                kt->emplace_back(mw, cw, -k);
            }
            load[mw] += k * dd->length;
            load[cw] -= k * dd->length;
        }
    }

    // Supports: steady arm (mass on the contact wire, spring unstressed in the static state)
    // and messenger support spring (preloaded: rest height above the static height).
    const auto& sn = mesh.supportNodes();
    for (std::size_t s = 0; s < sn.size(); ++s) {
        const Support& sup = cat.support(s);
        const int cw = fullIndex(sn[s], Wire::Contact, false);
        const int mw = fullIndex(sn[s], Wire::Messenger, false);
        if (terms.contactWire) {
            addPointMass(cw, sup.steadyArm.mass, mt, lumped, load);
            if (terms.supportSprings && sup.steadyArm.stiffness > 0.0 &&
                s < design.contactSupportHeight.size()) {
                if (kt)
                    kt->emplace_back(cw, cw, sup.steadyArm.stiffness);
                load[cw] += sup.steadyArm.stiffness * design.contactSupportHeight[s];
            }
        }
        if (terms.messengerWire && terms.supportSprings && !sup.messengerSupport.fixed &&
            s < design.messengerSpringRest.size() && !std::isnan(design.messengerSpringRest[s])) {
            if (kt)
                kt->emplace_back(mw, mw, sup.messengerSupport.stiffness);
            load[mw] += sup.messengerSupport.stiffness * design.messengerSpringRest[s];
        }
    }

    CatenaryMatrices out;
    out.fullStiffness.resize(nFull, nFull);
    out.fullStiffness.setFromTriplets(ktStore.begin(), ktStore.end());
    out.fullLoad = load;
    out.freeToFull = mesh.freeToFull();
    if (!terms.dynamicMatrices)
        return out;
    SparseMatrix fullMass(nFull, nFull);
    fullMass.setFromTriplets(mtStore.begin(), mtStore.end());
    out.stiffness = selectBlock(out.fullStiffness, out.freeToFull, out.freeToFull);
    out.mass = selectBlock(fullMass, out.freeToFull, out.freeToFull);
    out.lumpedMass.resize(static_cast<int>(out.freeToFull.size()));
    for (std::size_t i = 0; i < out.freeToFull.size(); ++i)
        out.lumpedMass[static_cast<int>(i)] = lumped[out.freeToFull[i]];
    return out;
}

SparseMatrix selectBlock(const SparseMatrix& a, const std::vector<int>& rows,
                         const std::vector<int>& cols) {
    std::vector<int> rowMap(a.rows(), -1), colMap(a.cols(), -1);
    for (std::size_t i = 0; i < rows.size(); ++i)
        rowMap[rows[i]] = static_cast<int>(i);
    for (std::size_t j = 0; j < cols.size(); ++j)
        colMap[cols[j]] = static_cast<int>(j);
    SparseMatrix out(static_cast<int>(rows.size()), static_cast<int>(cols.size()));
    if (std::is_sorted(rows.begin(), rows.end()) && std::is_sorted(cols.begin(), cols.end()) &&
        a.isCompressed()) {
        // Increasing maps keep each column's rows in order: fill the compressed storage directly.
        long nnz = 0;
        for (int c : cols)
            for (SparseMatrix::InnerIterator it(a, c); it; ++it)
                nnz += rowMap[it.row()] >= 0;
        out.reserve(nnz);
        for (std::size_t j = 0; j < cols.size(); ++j) {
            out.startVec(static_cast<int>(j));
            for (SparseMatrix::InnerIterator it(a, cols[j]); it; ++it)
                if (rowMap[it.row()] >= 0)
                    out.insertBack(rowMap[it.row()], static_cast<int>(j)) = it.value();
        }
        out.finalize();
        return out;
    }
    Triplets t;
    t.reserve(static_cast<std::size_t>(a.nonZeros()));
    for (int c = 0; c < a.outerSize(); ++c) {
        if (colMap[c] < 0)
            continue;
        for (SparseMatrix::InnerIterator it(a, c); it; ++it)
            if (rowMap[it.row()] >= 0)
                t.emplace_back(rowMap[it.row()], colMap[c], it.value());
    }
    out.setFromTriplets(t.begin(), t.end());
    return out;
}

}  // namespace catenaria::fem
