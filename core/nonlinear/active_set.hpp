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
// and kept as the window of indices where it is not negligible (the cut is at 1e-18 of the
// column's largest entry, far below round-off). So a contact that moves along the wire costs a
// new column only when it reaches new DOFs, and the corrections touch only windows.
//
// How a column is computed (issue 16, item 1): given A itself (reset with a matrix), by
// substitutions with a banded LDLᵀ of A that start at row k and stop where the column has
// decayed: forward y = L⁻¹eₖ from row k down until w consecutive rows (w the half-bandwidth,
// the recurrence's whole memory) are below 1e-21 of the largest |y|, then x = L⁻ᵀD⁻¹y upward
// from there until w consecutive rows are below 1e-21 of the largest |x|. The rows left out
// are then 1000× below the cut, so the window kept is the one a full solve gives and its
// values differ from it at round-off only. When the column does not decay within an eighth of
// the matrix each way (a static stiffness K: L⁻¹eₖ of a string does not decay at all), the
// column is a full solve, and so is every later one for this matrix: the measured decay
// decides, not the caller. The effective matrix of a time step (c0·M ≫ K) decays within a few
// elements, so a new column costs about a hundred rows instead of n.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <functional>
#include <unordered_map>
#include <vector>

#include "linalg/banded_ldlt.hpp"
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
    ActiveSetSolver(Solve solve, const Eigen::SparseMatrix<double>& a, double scale) {
        reset(std::move(solve), a, scale);
    }
    void reset(Solve solve, int size, double scale);
    // The same, with A given too: influence columns by truncated substitutions where they
    // decay (above), `solve` where they do not. A is copied (factorized here, O(n·w²)); it must
    // be the matrix `solve` inverts, symmetric positive definite.
    void reset(Solve solve, const Eigen::SparseMatrix<double>& a, double scale);

    // Solves for the element forces x given u_lin; `active` carries the active set from the
    // previous call (resized as needed). On return u holds the corrected solution.
    // Throws RunError when the iteration does not settle.
    //
    // Cost (issue 16, item 4): one sweep over the elements' sᵢ,lin (the fixed elements' b kept
    // flat, in one array), then only the elements an active correction reaches (its zᵢ's
    // windows), the active ones and those the linear prediction alone would switch are looked
    // at; every other element keeps sᵢ = sᵢ,lin exactly and cannot change state. An element
    // whose b changes (a contact) keeps its influence columns side by side over their common
    // windows while b stays on the same DOFs (the pantograph within one element), so only the
    // weights are new. No allocation once the sizes have been seen. The results are those of
    // the plain iteration over all elements, bit for bit.
    void solve(const std::vector<NonlinearElement>& elements, Vector& u, std::vector<char>& active,
               std::vector<double>& x);

    int lastIterations() const { return m_iterations; }
    // Influence columns computed by a full solve, and by truncated substitutions.
    long solvesDone() const { return m_solves; }
    long localColumns() const { return m_localColumns; }
    // A⁻¹eₖ as this solver computes it (locally where it can), zero outside its window.
    Vector influenceColumn(int dof);

  private:
    // A⁻¹eₖ restricted to [start, start + values.size()).
    struct Column {
        int start = 0;
        std::vector<double> values;
    };
    // zᵢ = Σₖ cₖ A⁻¹eₖ kept unsummed as its columns side by side over a window: row r holds
    // the `width` columns' entries at DOF start + r (zero where a column's window ends).
    struct Segment {
        int start = 0, rows = 0;
        std::vector<int> cols;     // entries of b whose columns meet this window, in b's order
        std::vector<double> data;  // rows × cols.size()
    };
    // The influence of one element: its segments and the b (indices) they were built for.
    // Fixed elements (cacheKey ≥ 0) hold zᵢ summed (width 1, coefficient 1).
    struct Influence {
        std::vector<int> index;
        std::vector<Segment> segments;
        bool summed = false;
    };
    const Column& column(int dof);
    // A⁻¹eₖ by truncated substitutions into m_work over [lo, hi]; false: it did not decay.
    bool localColumn(int dof, int& lo, int& hi);
    void build(const SparseVector& b, bool summed, Influence& out);
    const Influence& influence(const NonlinearElement& e, int i);
    // zᵢ at one DOF (0 outside its windows), and zᵢ·b.
    static double valueAt(const Influence& z, const std::vector<double>& coef, int dof);
    static double dot(const Influence& z, const std::vector<double>& coef, const SparseVector& b);
    // u += a·zᵢ.
    static void addTo(const Influence& z, const std::vector<double>& coef, double a, Vector& u);
    void prepareLayout(const std::vector<NonlinearElement>& el);

    Solve m_solve;
    // The banded LDLᵀ of A for local columns (empty: none, or A's columns do not decay).
    bool m_local = false;
    linalg::BandedLdlt m_band;
    long m_localColumns = 0;
    int m_size = 0;
    double m_scale = 1.0;
    std::vector<int> m_columnSlot;  // by DOF: index into m_columns, −1 none
    std::vector<Column> m_columns;
    std::unordered_map<int, Influence> m_fixed;  // by cache key
    std::vector<Influence> m_moving;             // by element position (cacheKey < 0)
    Vector m_work;
    // The elements of the last call, flat: b of element i at [m_ptr[i], m_ptr[i + 1]).
    std::vector<int> m_keys, m_ptr, m_idx;
    std::vector<double> m_val;
    // (DOF, element) of every fixed element's entries, by DOF: who a window reaches.
    std::vector<std::pair<int, int>> m_byDof;
    std::vector<int> m_movingElements;
    // Scratch of one solve.
    std::vector<double> m_sLin, m_ones;
    std::vector<char> m_linWants;
    std::vector<int> m_set, m_candidates, m_stamp, m_order;
    int m_stampNow = 0;
    std::vector<const Influence*> m_zs;
    std::vector<const std::vector<double>*> m_coefs;
    Eigen::MatrixXd m_h;
    Eigen::VectorXd m_rhs, m_xa;
    Eigen::PartialPivLU<Eigen::MatrixXd> m_lu;
    int m_iterations = 0;
    long m_solves = 0;
};

}  // namespace catenaria::dynamics
