// Assembly of one catenary's matrices (paper section 2): prestressed Hermite beams for the
// contact and messenger wire, dropper bars (linear part; tension-only is handled by the
// solvers), messenger-support and steady-arm springs, clamp, dropper and arm masses.
// Matrices are first built on the full node-by-node DOF list (4 per node, fixed ones included,
// index 4·node + slot) and then reduced to the free DOFs of CatenaryMesh::dof().
#pragma once

#include <Eigen/SparseCore>
#include <vector>

#include "fem/catenary_mesh.hpp"

namespace catenaria::fem {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Vector = Eigen::VectorXd;

// A dropper as built: from the dropper-length calculation.
struct DropperDesign {
    double preload = 0.0;          // N, static tension
    double geometricLength = 0.0;  // m, messenger minus contact-wire height in the static state
    double length = 0.0;           // m, unstretched length (geometric − preload / stiffness)
    double stiffness = 0.0;        // N/m
    double mass = 0.0;             // kg, dropper wire (half lumped at each clamp)
    // m, unstretched − geometric length of a dropper that is slack in the static state (the
    // as-built statics; then preload = 0); 0 for a taut one.
    double slack = 0.0;
};

// What the statics decide about the catenary before it is assembled for dynamics.
struct CatenaryDesign {
    std::vector<DropperDesign> droppers;       // in mesh order (along the line)
    std::vector<double> messengerReaction;     // N, upward reaction at each support
    std::vector<double> messengerSpringRest;   // m, unloaded spring height (NaN when fixed)
    std::vector<double> contactSupportHeight;  // m, static contact-wire height at each support
    Vector staticState;                        // full DOF list, absolute heights and slopes
};

// Full index of a contact- or messenger-wire DOF slot (stitch wires: CatenaryMesh::fullIndex).
inline int fullIndex(int node, Wire wire, bool rotation) {
    return 4 * node + 2 * static_cast<int>(wire) + (rotation ? 1 : 0);
}

struct CatenaryMatrices {
    SparseMatrix stiffness;       // K on the free DOFs (linear part, all droppers taut)
    SparseMatrix mass;            // consistent M on the free DOFs
    Vector lumpedMass;            // diagonal lumped M on the free DOFs
    SparseMatrix fullStiffness;   // K on the full DOF list
    Vector fullLoad;              // absolute static loads on the full DOF list (gravity, spring
                                  // rests, unstretched dropper lengths), N
    std::vector<int> freeToFull;  // full index of each free DOF
};

// Which terms the assembly includes (the dropper-length calculation assembles single wires).
struct AssemblyTerms {
    bool contactWire = true;
    bool messengerWire = true;
    bool droppers = true;
    bool supportSprings = true;
    bool stitchWires = true;  // stitch wires, with the upper clamps of their droppers
    // The mass matrices and the free-DOF blocks (stiffness, mass, lumped mass). The statics need
    // only fullStiffness and fullLoad: without these the assembly allocates about a third.
    bool dynamicMatrices = true;
    // The stiffness matrix (fullStiffness, and stiffness with dynamicMatrices); false: only the
    // loads, for the dropper-length calculation's rounds after its first.
    bool stiffness = true;
};

CatenaryMatrices assembleCatenary(const CatenaryMesh& mesh, const CatenaryDesign& design,
                                  AssemblyTerms terms = {});

// Selects the rows/columns `rows` × `cols` of a full matrix (built column by column, without a
// triplet list, when both index lists are increasing, as the mesh's are).
SparseMatrix selectBlock(const SparseMatrix& a, const std::vector<int>& rows,
                         const std::vector<int>& cols);

}  // namespace catenaria::fem
