// The pantograph's four-bar frame (paper section 3, Fig. 2): bars a = OA, b = AB, c = BC and the
// fixed d = OC at angle φ; the head mass E on its suspension k_E above the point D of the arm ABD.
// Angles from the fixed x axis (eq. 5); points of AB given in its local axes (u along AB, v
// normal, origin A). SI units, angles in rad.
//
// Closure (eq. 3, corrected): a·e(α) + b·e(β) = d·e(φ) + c·e(γ), e(θ) = (cos θ, sin θ), γ the
// angle of C→B. The paper prints the second component with c·cos(γ−φ): it must be c·sin(γ−φ).
// β′, γ′ and β″, γ″ come from differentiating the closure (implicit differentiation).
//
// Energy: H(α) = I_O + I_C γ′² + I_G β′² + m_B |G′|² (eq. 8); I(α) = H / y_D′² (eq. 10);
// the frame's equation in y_D (eq. 13): I ÿ_D + J ẏ_D² + (k_O (α − α_k) − M_O)/y_D′ − k_E (y_E −
// y_D) = 0, with J = ½ dI/dy_D = ½ I′(α)/y_D′ (the paper's centrifugal coefficient; from d/dt(I ẏ)
// − ½ ∂I/∂y ẏ²). The spring at O is taken unstressed at α_k (the paper writes ½ k_O α², i.e. α_k =
// 0).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/pantograph.hpp"

namespace catenaria::linkage {

struct Linkage {
    std::string name;
    double a = 0, b = 0, c = 0, d = 0, phi = 0;  // m, rad
    double uG = 0, vG = 0;                       // centre of gravity of AB, local axes of AB (m)
    double uD = 0, vD = 0;  // the point D carrying the head, local axes of AB (m)
    double I_O = 0;         // kg·m², bar OA about O
    double I_C = 0;         // kg·m², bar BC about C
    double I_G = 0;         // kg·m², bar AB about G
    double m_B = 0;         // kg, bar AB
    double k_O = 0, alphaK = 0, M_O = 0, c_O = 0;  // N·m/rad, rad, N·m, N·m·s/rad at O
    double m_E = 0, k_E = 0, c_E = 0;              // head mass (kg), suspension (N/m, N·s/m)
    int branch = 1;                                // assembly branch: sign of (C−A)×(B−A)
    double alphaMin = 0, alphaMax = 0;             // working range (rad)
};

struct FrameState {
    double alpha = 0, beta = 0, gamma = 0;
    double dBeta = 0, dGamma = 0;    // dβ/dα, dγ/dα
    double d2Beta = 0, d2Gamma = 0;  // second derivatives
};

struct PointMotion {
    double x = 0, y = 0;      // m
    double dx = 0, dy = 0;    // d/dα
    double d2x = 0, d2y = 0;  // d²/dα²
};

// Problems of the definition (lengths, inertias, range), one sentence each.
std::vector<std::string> validateLinkage(const Linkage& l);

// Solves the closure at α on the linkage's branch. Empty when the loop cannot close there (or
// sits on a dead centre); *why says which.
std::optional<FrameState> solveFrame(const Linkage& l, double alpha, std::string* why = nullptr);
// A point (u, v) of AB in the local axes of AB (eq. 5–6).
PointMotion pointOnAB(const Linkage& l, const FrameState& s, double u, double v);

struct Inertia {
    double H = 0, dH = 0;  // kg·m², d/dα (eq. 8)
    double yD = 0, dyD = 0, d2yD = 0;
    double I = 0;  // kg (eq. 10)
    double J = 0;  // kg/m (eq. 13)
};
Inertia inertiaAt(const Linkage& l, const FrameState& s);

// The working angle where D is at height h (m), found by bisection over the working range;
// throws InputError when h is out of reach.
double alphaForHeight(const Linkage& l, double h);

// Equivalent lumped model at α0 (eq. 14–15): m_D = I(α0), k_D = d/dy_D of the frame's elastic
// and actuator force, F = static uplift force at α0 (on the frame mass).
struct Equivalent {
    double alpha0 = 0, height = 0;
    double m_D = 0, k_D = 0, F = 0, c_D = 0;
};
Equivalent equivalentAt(const Linkage& l, double alpha0);
// The two-mass lumped pantograph (head m_E on k_E, c_E; frame m_D on k_D, c_D; static force F).
PantographType lumpedPantograph(const Linkage& l, const Equivalent& e);

// The full nonlinear frame (eq. 13 with I(α), J(α)) in the coordinates (α, y_E), integrated by
// classical RK4: H α̈ + ½ H′ α̇² + k_O (α − α_k) + c_O α̇ − k_E (y_E − y_D) y_D′ − c_E (ẏ_E − ẏ_D)
// y_D′ = M_O, m_E ÿ_E + k_E (y_E − y_D) + c_E (ẏ_E − ẏ_D) = −F_contact.
struct FrameMotion {
    double alpha = 0, dAlpha = 0, yE = 0, dyE = 0;
};
FrameMotion stepNonlinearFrame(const Linkage& l, const FrameMotion& s, double contactForce,
                               double dt);
// Kinetic plus potential energy of the free frame (no contact force), J.
double frameEnergy(const Linkage& l, const FrameMotion& s);
// Static equilibrium of the frame under a constant contact force at working height h: α0, y_E.
FrameMotion frameEquilibrium(const Linkage& l, double alpha0, double contactForce);

// A bundled example: an illustrative single-arm pantograph (see linkage_example.cpp).
Linkage exampleLinkage();

}  // namespace catenaria::linkage
