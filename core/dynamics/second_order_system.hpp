// What the time integrators see: M ü + C u̇ + K u + Σ xᵢ(u) bᵢ = f, with the fixed non-linear
// elements (droppers) and, per step, the contact elements from a ContactProvider.
// System (system.hpp) is the pantograph–catenary one; tests build small ones of their own.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

#include "dynamics/active_set.hpp"

namespace catenaria::dynamics {

using SparseMatrix = Eigen::SparseMatrix<double>;

class SecondOrderSystem {
  public:
    virtual ~SecondOrderSystem() = default;
    virtual int size() const = 0;
    virtual const SparseMatrix& stiffness() const = 0;
    virtual const SparseMatrix& mass() const = 0;
    virtual const SparseMatrix& damping() const = 0;
    // Diagonal of M when it is lumped (empty otherwise).
    virtual const Vector& lumpedMass() const = 0;
    virtual const Vector& load() const = 0;
    // Non-linear elements whose b never changes (droppers).
    virtual const std::vector<NonlinearElement>& droppers() const = 0;
    // For the stable step of central differences: a diagonal stiffness bound of the penalty
    // contacts (N/m per DOF; empty when none) and the largest Rayleigh coefficients.
    virtual Vector contactStiffnessBound() const { return {}; }
    virtual double rayleighAlpha() const { return 0.0; }
    virtual double rayleighBeta() const { return 0.0; }
};

}  // namespace catenaria::dynamics
