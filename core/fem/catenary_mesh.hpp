// Finite-element mesh of one catenary: a common grid of nodes for contact and messenger wire,
// with nodes exactly on every support and dropper and no element longer than the maximum.
// Four DOFs per node, interleaved so that the stiffness is banded (small factor):
//   [contact w, contact θ, messenger w, messenger θ]; a vertically fixed w has no DOF.
// A stitch wire (core/model/stitch_wire.hpp) adds, node by node after those four, its own w and
// θ at the nodes strictly between its clamps and its θ at the clamps; at a clamp its w is the
// messenger's (the same DOF). Nodes fall exactly on the stitch wire's clamps and droppers.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "model/catenary.hpp"

namespace catenaria::fem {

enum class Wire { Contact = 0, Messenger = 1, Stitch = 2 };

struct MeshDropper {
    int node = 0;               // node index carrying both clamps
    int span = 0;               // 0-based span index (of the span it lies in)
    int index = 0;              // 0-based dropper index within its span, or within its stitch wire
    int stitchSupport = -1;     // support whose stitch wire carries it; −1: the messenger does
    double x = 0.0;             // m, absolute position along the track
    double designHeight = 0.0;  // m, designed contact-wire height at the dropper
    DropperType type;
    std::optional<double> cutLength;  // m, unstretched length as cut (as-built statics)
};

// Designed contact-wire height at dropper `dropper` of span `span` (0-based), m. Precedence
// (core/model/catenary.hpp): the dropper's own height; else the straight line between the two
// support heights minus the dropper's pre-sag; else that line minus the span's pre-sag parabola
// 4·s·ξ(1−ξ), ξ = position / length.
double designedDropperHeight(const Catenary& catenary, std::size_t span, std::size_t dropper);

// A stitch wire as meshed: its support, the nodes of its two clamps (ascending).
struct MeshStitchWire {
    int support = 0;
    int firstNode = 0, lastNode = 0;
    const StitchWire* wire = nullptr;  // owned by the catenary
};

class CatenaryMesh {
  public:
    CatenaryMesh(const Catenary& catenary, double maxElementLength);

    const Catenary& catenary() const { return *m_catenary; }
    int nodeCount() const { return static_cast<int>(m_x.size()); }
    double x(int node) const { return m_x[node]; }
    const std::vector<double>& positions() const { return m_x; }
    // Node index of support i (0 … spans), ascending along the track.
    const std::vector<int>& supportNodes() const { return m_supportNodes; }
    const std::vector<MeshDropper>& droppers() const { return m_droppers; }
    // Node indices where both wires are vertically fixed (line ends or anchors).
    const std::vector<int>& fixedNodes() const { return m_fixedNodes; }

    // DOF index of (node, wire, rotation?) inside this catenary's block, or -1 when fixed (or,
    // for Wire::Stitch, when no stitch wire passes the node).
    int dof(int node, Wire wire, bool rotation) const {
        return m_dofs[fullIndex(node, wire, rotation)];
    }
    int dofCount() const { return m_dofCount; }
    // Index in the full DOF list (every slot, fixed ones included): 4·node + slot for the contact
    // and messenger wire, 4·nodes + 2·node + (θ ? 1 : 0) for a stitch wire; a stitch wire's w at
    // its clamp is the messenger's w. fem::fullIndex() is the same for the two main wires.
    int fullIndex(int node, Wire wire, bool rotation) const {
        if (wire != Wire::Stitch)
            return 4 * node + 2 * static_cast<int>(wire) + (rotation ? 1 : 0);
        if (!rotation && m_stitchClamp[node])
            return 4 * node + 2;
        return 4 * nodeCount() + 2 * node + (rotation ? 1 : 0);
    }
    int fullDofCount() const { return 6 * nodeCount(); }
    // Full index of every free DOF, in the order of the free DOFs.
    const std::vector<int>& freeToFull() const { return m_freeToFull; }
    const std::vector<MeshStitchWire>& stitchWires() const { return m_stitchWires; }
    // Whether a stitch wire has its own vertical DOF at the node (strictly between its clamps).
    bool hasStitchDisplacement(int node) const { return m_stitchInterior[node] != 0; }

    // Designed contact-wire height at x, m. Only binding at droppers (where it is
    // designedDropperHeight); between the droppers the wire hangs as the statics say. In a span
    // whose droppers all follow the parabola it is the support line minus the parabola; in a
    // span with per-dropper heights or pre-sags it is the straight line through the designed
    // points (supports and droppers).
    double designContactHeight(double x) const;
    // Designed messenger height at support i, m.
    double messengerSupportHeight(int support) const;
    // Element containing x (the one to its left at a node), and the local coordinate in it.
    int elementAt(double x, double& local) const;
    double elementLength(int e) const { return m_x[e + 1] - m_x[e]; }
    int elementCount() const { return nodeCount() - 1; }

  private:
    const Catenary* m_catenary;
    std::vector<double> m_x;
    std::vector<int> m_supportNodes;
    std::vector<int> m_fixedNodes;
    std::vector<MeshDropper> m_droppers;
    std::vector<MeshStitchWire> m_stitchWires;
    std::vector<char> m_stitchClamp, m_stitchInterior;  // per node
    std::vector<int> m_dofs;
    std::vector<int> m_freeToFull;
    int m_dofCount = 0;
};

}  // namespace catenaria::fem
