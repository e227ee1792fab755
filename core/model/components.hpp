// Catalogue components used by a catenary: wire types, dropper types, steady arms, supports.
// Plain structs, SI units throughout (m, kg, N, s). No behaviour beyond small helpers.
#pragma once

#include <optional>
#include <string>

namespace catenaria {

// A wire type (contact or messenger wire): linear mass, axial and bending stiffness.
struct WireType {
    std::string name;
    double linearMass = 0.0;  // kg/m
    double ea = 0.0;          // axial stiffness EA, N (not used by the 2-D tensioned-beam model)
    double ei = 0.0;          // bending stiffness EI, N·m²
};

// A dropper type: tension-only bar between messenger and contact wire.
// Its axial stiffness is either given directly (stiffness > 0) or as EA, then k = EA / length.
struct DropperType {
    std::string name;
    double stiffness = 0.0;           // N/m, used when > 0
    double ea = 0.0;                  // N, used when stiffness == 0: k = EA / L
    double linearMass = 0.0;          // kg/m of dropper wire
    double clampMassContact = 0.0;    // kg, clamp on the contact wire
    double clampMassMessenger = 0.0;  // kg, clamp on the messenger wire

    // Axial stiffness for a dropper of the given (unstretched) length, N/m.
    double stiffnessFor(double length) const {
        return stiffness > 0.0 ? stiffness : (length > 0.0 ? ea / length : 0.0);
    }
};

// The steady (registration) arm at a support: lumped mass on the contact wire and a vertical
// spring to the support. The spring is unstressed in the static state (assumption [A]: the arm
// registers the wire laterally and carries no designed vertical load).
struct SteadyArm {
    double mass = 0.0;       // kg
    double stiffness = 0.0;  // N/m
};

// The messenger wire's support: fixed vertically, or a vertical spring. The spring is preloaded
// so that the messenger sits at its designed height in the static state.
struct MessengerSupport {
    bool fixed = false;
    double stiffness = 0.0;  // N/m, when not fixed
};

}  // namespace catenaria
