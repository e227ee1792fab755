// Two-node Hermite element of a prestressed Euler–Bernoulli beam (paper section 2).
// DOFs per element, in order: [w1, θ1, w2, θ2] (vertical displacement in m, rotation in rad).
// Strain energy: ½∫EI w''² dx + ½∫T w'² dx (bending plus the geometric stiffness of the tension).
#pragma once

#include <Eigen/Dense>

namespace catenaria::fem {

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

// ∫ EI N''ᵀ N'' dx, N/m (translations) — classic cubic beam stiffness.
Matrix4 bendingStiffness(double ei, double h);
// ∫ T N'ᵀ N' dx — geometric stiffness of the tension T (N).
Matrix4 geometricStiffness(double tension, double h);
// ∫ ρ Nᵀ N dx — consistent mass, ρ in kg/m.
Matrix4 consistentMass(double rho, double h);
// Row-sum-free HRZ lumping of the consistent mass: ρh/2 on each translation, ρh³/78 on each
// rotation (diagonal scaled so that the translational mass is exact).
Vector4 lumpedMass(double rho, double h);
// Consistent nodal loads of a uniform load q (N/m, positive upward).
Vector4 uniformLoad(double q, double h);
// Hermite shape functions at local coordinate s ∈ [0, h].
Vector4 shapeFunctions(double s, double h);
// Their first derivative d/dx at s.
Vector4 shapeDerivatives(double s, double h);

}  // namespace catenaria::fem
