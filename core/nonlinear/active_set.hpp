// Exact treatment of the few non-linear elements (slack droppers, contacts) on top of a linear
// system factorized once: low-rank corrections solved by an active-set iteration.
//
// With A the (effective) matrix and r the right-hand side, the solution is
//   u = u_lin − c·Σ xᵢ zᵢ,  u_lin = A⁻¹r,  zᵢ = A⁻¹bᵢ,
// and sᵢ = bᵢᵀu = sᵢ,lin − c·Σⱼ Gᵢⱼ xⱼ with Gᵢⱼ = bᵢᵀzⱼ. Each element's law (contact_law.hpp) is
// piecewise linear; guessing which piece holds (the active set) turns it into a small dense
// linear system over the active elements; the guess is corrected until it is consistent
// (a semismooth Newton iteration; for these P-matrix problems it ends in a few rounds).
// zᵢ = Σₖ bᵢₖ A⁻¹eₖ is built from influence columns A⁻¹eₖ of single DOFs, each computed once
// by a full solve and kept as the window of indices where it is not negligible (for the
// effective matrix of a time step they decay within a few elements; the cut is at 1e-18 of
// the column's largest entry, far below round-off). So a contact that moves along the wire
// costs a new solve only when it reaches new DOFs, and the corrections touch only windows.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <unordered_map>
#include <vector>

#include "nonlinear/contact_law.hpp"

namespace catenaria::dynamics {

using Vector = Eigen::VectorXd;

// A sparse vector over the global DOFs.
struct SparseVector {
    std::vector<int> index;
    std::vector<double> value;
    double dot(const Vector& u) const {
        double s = 0.0;
        for (std::size_t k = 0; k < index.size(); ++k)
            s += value[k] * u[index[k]];
        return s;
    }
    void addTo(Vector& u, double a) const {
        for (std::size_t k = 0; k < index.size(); ++k)
            u[index[k]] += a * value[k];
    }
};

// A dense slice [start, start + values.size()) of a vector over the global DOFs.
struct Window {
    int start = 0;
    Vector values;
    double dot(const SparseVector& b) const {
        double s = 0.0;
        const int end = start + static_cast<int>(values.size());
        for (std::size_t k = 0; k < b.index.size(); ++k)
            if (b.index[k] >= start && b.index[k] < end)
                s += b.value[k] * values[b.index[k] - start];
        return s;
    }
    void addTo(Vector& u, double a) const {
        u.segment(start, values.size()).noalias() += a * values;
    }
};

struct NonlinearElement {
    SparseVector b;
    ScalarLaw law;
    int cacheKey = -1;  // >= 0: b never changes, zᵢ may be cached under this key
};

class ActiveSetSolver {
  public:
    using Solve = std::function<void(Vector&)>;  // in place: v ← A⁻¹v
    ActiveSetSolver() = default;
    ActiveSetSolver(Solve solve, int size, double scale) { reset(std::move(solve), size, scale); }
    void reset(Solve solve, int size, double scale);

    // Solves for the element forces x given u_lin; `active` carries the active set from the
    // previous call (resized as needed). On return u holds the corrected solution.
    // Throws RunError when the iteration does not settle.
    void solve(const std::vector<NonlinearElement>& elements, Vector& u, std::vector<char>& active,
               std::vector<double>& x);

    int lastIterations() const { return m_iterations; }
    long solvesDone() const { return m_solves; }

  private:
    const Window& column(int dof);
    void combine(const SparseVector& b, Window& out);
    const Window& z(const NonlinearElement& e, int i);
    Solve m_solve;
    int m_size = 0;
    double m_scale = 1.0;
    std::unordered_map<int, Window> m_columns;   // A⁻¹eₖ by DOF
    std::unordered_map<int, Window> m_elements;  // zᵢ of fixed elements by cache key
    std::vector<Window> m_scratch;
    Vector m_work;
    int m_iterations = 0;
    long m_solves = 0;
};

}  // namespace catenaria::dynamics
