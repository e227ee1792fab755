// The bundled example linkage: an illustrative single-arm high-speed pantograph. Not a specific
// product: the dimensions and masses are of the order seen on published drawings and lumped
// models of single-arm pantographs (lower arm about 1.7 m, upper arm about 2 m with a 0.3 m
// lever behind the knee, a frame of about 20 kg, a head of 7 kg like the EN 50318 head of
// 7.2 kg); the actuator torque is set so that the static uplift force is 120 N (the EN 50318
// reference value) at a working height of 1.9 m above the base hinge. [A] throughout.
#include <cmath>
#include <numbers>

#include "linkage/four_bar.hpp"

namespace catenaria::linkage {

Linkage exampleLinkage() {
    constexpr double deg = std::numbers::pi / 180.0;
    Linkage l;
    l.name = "illustrative single-arm pantograph";
    l.a = 1.70;           // lower arm O–A (knee)
    l.b = 0.30;           // lever A–B of the upper arm, behind the knee
    l.c = 1.855;          // coupling rod B–C
    l.d = 0.35;           // base: O–C
    l.phi = -60.0 * deg;  // C below and ahead of O
    l.uD = -1.75;         // the head end D of the upper arm, ahead of the knee (opposite B)
    l.vD = 0.0;
    l.uG = -0.725;  // middle of B–D
    l.vG = 0.0;
    l.m_B = 6.0;                        // upper arm, kg
    l.I_G = 6.0 * 2.05 * 2.05 / 12.0;   // slender bar of 2.05 m about its centre
    l.I_O = 10.0 * 1.7 * 1.7 / 3.0;     // lower arm, 10 kg, about its end
    l.I_C = 2.0 * 1.855 * 1.855 / 3.0;  // coupling rod, 2 kg, about its end
    l.k_O = 400.0;                      // N·m/rad, torsion spring at O, unstressed at 40°
    l.alphaK = 40.0 * deg;
    l.c_O = 15.0;    // N·m·s/rad
    l.m_E = 7.0;     // head, kg
    l.k_E = 7000.0;  // head suspension, N/m
    l.c_E = 30.0;    // N·s/m
    l.branch = 1;
    l.alphaMin = 20.0 * deg;
    l.alphaMax = 60.0 * deg;
    // Actuator torque for F = 120 N at y_D = 1.9 m: M_O = F·y_D′ + k_O (α0 − α_k).
    l.M_O = 0.0;
    const double a0 = alphaForHeight(l, 1.9);
    const auto s = solveFrame(l, a0);
    const double dyD = inertiaAt(l, *s).dyD;
    l.M_O = 120.0 * dyD + l.k_O * (a0 - l.alphaK);
    return l;
}

}  // namespace catenaria::linkage
