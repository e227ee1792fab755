// Scalar laws of the system's non-linear elements, all written as a force x along a vector b
// (force on the structure = −x·b) as a function of s = bᵀu:
//  - dropper (b = e_messenger − e_contact, K holds its linear bar k·bbᵀ): x = max(0, −P − k·s),
//    the correction that cancels compression (tension-only, P the static preload);
//  - contact (b = e_head − Σ wₖ e_wire,k, section 4, eq. 17): penetration δ = s − g with g the
//    static wire height under the head; penalty x = k·max(0, δ); Lagrange: δ ≤ 0, x ≥ 0, x·δ = 0.
//    A massless contact element of stiffness kₑ (eq. 16) in series: k = 1/(1/k꜀ + 1/kₑ) for
//    penalty, and for Lagrange the constraint on the massless DOF leaves x = kₑ·max(0, δ).
#pragma once

namespace catenaria::dynamics {

enum class LawKind { Dropper, Penalty, Lagrange };

struct ScalarLaw {
    LawKind kind = LawKind::Penalty;
    double stiffness = 0.0;  // N/m: dropper k, or the (series) contact stiffness
    double offset = 0.0;     // dropper: preload P (N); contact: g (m)
};

// The force of the law at s, for the explicit integrator (Lagrange excluded).
inline double lawForce(const ScalarLaw& l, double s) {
    switch (l.kind) {
        case LawKind::Dropper: {
            const double t = l.offset + l.stiffness * s;
            return t < 0.0 ? -t : 0.0;
        }
        case LawKind::Penalty: {
            const double d = s - l.offset;
            return d > 0.0 ? l.stiffness * d : 0.0;
        }
        case LawKind::Lagrange:
            break;
    }
    return 0.0;
}

}  // namespace catenaria::dynamics
