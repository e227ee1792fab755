#include "fem/beam_element.hpp"

namespace catenaria::fem {

Matrix4 bendingStiffness(double ei, double h) {
    Matrix4 k;
    const double h2 = h * h;
    k << 12, 6 * h, -12, 6 * h,         //
        6 * h, 4 * h2, -6 * h, 2 * h2,  //
        -12, -6 * h, 12, -6 * h,        //
        6 * h, 2 * h2, -6 * h, 4 * h2;
    return k * (ei / (h2 * h));
}

Matrix4 geometricStiffness(double tension, double h) {
    Matrix4 k;
    const double h2 = h * h;
    k << 36, 3 * h, -36, 3 * h,      //
        3 * h, 4 * h2, -3 * h, -h2,  //
        -36, -3 * h, 36, -3 * h,     //
        3 * h, -h2, -3 * h, 4 * h2;
    return k * (tension / (30.0 * h));
}

Matrix4 consistentMass(double rho, double h) {
    Matrix4 m;
    const double h2 = h * h;
    m << 156, 22 * h, 54, -13 * h,        //
        22 * h, 4 * h2, 13 * h, -3 * h2,  //
        54, 13 * h, 156, -22 * h,         //
        -13 * h, -3 * h2, -22 * h, 4 * h2;
    return m * (rho * h / 420.0);
}

Vector4 lumpedMass(double rho, double h) {
    const double m = rho * h;
    return Vector4(0.5 * m, m * h * h / 78.0, 0.5 * m, m * h * h / 78.0);
}

Vector4 uniformLoad(double q, double h) {
    return Vector4(0.5 * q * h, q * h * h / 12.0, 0.5 * q * h, -q * h * h / 12.0);
}

Vector4 shapeFunctions(double s, double h) {
    const double x = s / h, x2 = x * x, x3 = x2 * x;
    return Vector4(1 - 3 * x2 + 2 * x3, h * (x - 2 * x2 + x3), 3 * x2 - 2 * x3, h * (x3 - x2));
}

Vector4 shapeDerivatives(double s, double h) {
    const double x = s / h, x2 = x * x;
    return Vector4((-6 * x + 6 * x2) / h, 1 - 4 * x + 3 * x2, (6 * x - 6 * x2) / h, 3 * x2 - 2 * x);
}

}  // namespace catenaria::fem
