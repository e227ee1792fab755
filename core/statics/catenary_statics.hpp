// Statics of one catenary: dropper-length calculation and the check of the assembled model.
//
// Dropper-length calculation (the EN 50318 modelling rule, general geometry):
//  1. the contact wire alone, held at its designed height at every dropper (and fixed at the
//     line ends), under its weight, the contact clamps, half the dropper masses and the steady
//     arms' masses: the reactions at the droppers are the dropper preloads;
//  2. the messenger alone, held at its designed height at the supports, under its weight, the
//     messenger clamps, half the dropper masses and the preloads: its shape at the droppers;
//  3. unstretched length = messenger − contact-wire height − preload / stiffness. The dropper
//     masses depend on the lengths, so 1–3 repeat until the lengths settle (3–4 rounds).
// Then the whole catenary is assembled with those droppers (and the support springs preloaded
// by the messenger reactions) and solved under gravity: it must reproduce the design.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "fem/catenary_assembly.hpp"
#include "fem/catenary_mesh.hpp"
#include "nonlinear/active_set.hpp"

namespace catenaria::statics {

struct StaticCheck {
    // m, |solved − designed| contact-wire height at the droppers: the design statics' error; for
    // the as-built statics the line's largest deviation from its drawing (not an error).
    double maxHeightError = 0.0;
    double maxStateError = 0.0;  // m, largest difference of any DOF from the design statics
    fem::Vector solvedState;     // full DOF list, absolute heights and slopes
    // The as-built statics (as_built_statics.hpp); zero for the design statics.
    bool asBuilt = false;
    int slackDroppers = 0;      // droppers that carry nothing in the static state
    double largestSlack = 0.0;  // m, largest unstretched − geometric length of a slack one
    double residual = 0.0;    // relative equilibrium residual ‖K y − f‖ / ‖f‖ at the end
    int activeSetRounds = 0;  // solves until the set of slack droppers settled
};

// How strictly the dropper-length calculation judges the drawing.
enum class DesignRule {
    // The drawing must be buildable with tension-only droppers (the design statics).
    TensionOnly,
    // A compressive preload is computed as it is (the length then comes out longer than the
    // geometric one, so the dropper as cut hangs slack): the as-built statics take the support
    // data and the lengths of the droppers without a cut length from the drawing this way.
    AllowCompression,
};

// Dropper-length calculation. Throws InputError when the design cannot be built with
// tension-only droppers (a compressive preload, a messenger below the contact wire) and names
// the catenary, span and dropper; with DesignRule::AllowCompression only a messenger below the
// contact wire (or a force that is not finite) is refused.
fem::CatenaryDesign designCatenary(const fem::CatenaryMesh& mesh, const std::string& where,
                                   DesignRule rule = DesignRule::TensionOnly);

// Full index of the DOF a dropper hangs from: the messenger's, or its stitch wire's.
int dropperUpperIndex(const fem::CatenaryMesh& mesh, const fem::MeshDropper& d);

// Name of a dropper for messages: "catenary 1, span 3, dropper 4" or
// "catenary 1, support 5, stitch dropper 2".
std::string dropperName(const std::string& where, const fem::MeshDropper& d);

// Solves the assembled catenary with the designed droppers under gravity.
StaticCheck checkAssembledStatics(const fem::CatenaryMesh& mesh, const fem::CatenaryDesign& design);

// The tension-only droppers of a catenary as non-linear elements (b = e_messenger − e_contact,
// law x = max(0, −P − k·s)), DOF indices shifted by `offset`; cache keys from `firstKey` on.
std::vector<dynamics::NonlinearElement> dropperElements(const fem::CatenaryMesh& mesh,
                                                        const fem::CatenaryDesign& design,
                                                        int offset = 0, int firstKey = 0);

// Solves K y = f for the unknown DOFs with the prescribed ones held at their values; returns
// the full vector, and the reactions (K y − f) at the prescribed DOFs.
fem::Vector solvePrescribed(const fem::SparseMatrix& k, const fem::Vector& f,
                            const std::vector<int>& unknown, const std::vector<int>& prescribed,
                            const fem::Vector& prescribedValues, fem::Vector* reactions);

// The same for one K and one split into unknown / prescribed DOFs and many load vectors: K_uu
// is factorized once (the dropper-length calculation solves each wire once per round with only
// the loads changed). Each solve gives the numbers solvePrescribed gives, bit for bit.
class PrescribedSolver {
  public:
    // Throws RunError when K_uu is singular (a wire held nowhere).
    PrescribedSolver(fem::SparseMatrix k, std::vector<int> unknown, std::vector<int> prescribed);
    ~PrescribedSolver();
    fem::Vector solve(const fem::Vector& f, const fem::Vector& prescribedValues,
                      fem::Vector* reactions) const;

  private:
    struct Factor;
    fem::SparseMatrix m_k, m_kup;
    std::vector<int> m_unknown, m_prescribed;
    std::unique_ptr<Factor> m_factor;
};

}  // namespace catenaria::statics
