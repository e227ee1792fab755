// As-built statics: the catenary hung from droppers of given unstretched length (issue 23).
//
// The design statics (catenary_statics.hpp) go from the drawing to the droppers: every
// dropper's length is what holds the contact wire at its designed height. A line is built the
// other way round: droppers are cut to a schedule, hung, and the wires settle where the
// equilibrium puts them; a dropper too long for the place it hangs carries nothing. Here:
//
//   K₀ y + Σ_d T_d(y) b_d = f₀,   T_d = max(0, k_d (b_dᵀ y − L_d)),   b_d = e_upper − e_contact,
//
// with K₀, f₀ the wires, support springs, steady arms and every mass of the FE model of the
// dynamics (the same assembly, fem/catenary_assembly.hpp), y the absolute heights and slopes,
// L_d the unstretched length as cut (Dropper::cutLength; the drawing's computed length for a
// dropper without one) and k_d = EA/L_d of the dropper type. The tension-only law makes it
// piecewise linear: the set of taut droppers is guessed (all of them first), the linear system of
// that set solved, and the set corrected to the signs of the solved tensions until it repeats —
// the active set of the dynamics (nonlinear/active_set.hpp), here on the static stiffness.
//
// The support data come from the drawing (the design statics of the same catenary with
// DesignRule::AllowCompression): the messenger springs' rest heights, the steady arms'
// unstressed heights and the heights of the fixed DOFs. With every dropper cut to the drawing's
// own computed length the result is the design statics' state (to round-off) with no dropper
// slack.
#pragma once

#include <string>

#include "fem/catenary_assembly.hpp"
#include "fem/catenary_mesh.hpp"
#include "statics/catenary_statics.hpp"

namespace catenaria::statics {

struct AsBuiltStatics {
    // The droppers as hung: length = as cut, geometricLength and preload (≥ 0) of the
    // equilibrium, slack > 0 for a dropper that carries nothing; staticState the equilibrium.
    fem::CatenaryDesign design;
    StaticCheck check;  // asBuilt = true; maxHeightError = the deviation from the drawing
};

// `drawing`: designCatenary(mesh, where, DesignRule::AllowCompression). Throws RunError (one
// sentence naming `where`) when there is no equilibrium: a wire held by nothing once its droppers
// are slack, a set of slack droppers that does not settle, or a residual above 1e-9 of the loads.
AsBuiltStatics solveAsBuilt(const fem::CatenaryMesh& mesh, const fem::CatenaryDesign& drawing,
                            const std::string& where);

}  // namespace catenaria::statics
