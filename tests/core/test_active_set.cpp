// The local active-set solver (nonlinear/active_set.hpp) against the plain iteration over every
// element with dense zᵢ = A⁻¹bᵢ: the same forces and the same corrected solution, over a sequence
// of calls in which contacts move (new weights on the same DOFs, then new DOFs) and droppers
// far from every contact go slack on their own.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <random>

#include "dynamics/system.hpp"
#include "linalg/sparse_factor.hpp"
#include "model/reference_cases.hpp"
#include "nonlinear/active_set.hpp"
#include "statics/line_statics.hpp"

using namespace catenaria;
using dynamics::LawKind;
using dynamics::NonlinearElement;
using dynamics::Vector;

namespace {

// The plain semismooth iteration, every element every round, dense influence vectors.
void referenceSolve(const Eigen::MatrixXd& ainv, double scale,
                    const std::vector<NonlinearElement>& el, Vector& u, std::vector<char>& active,
                    std::vector<double>& x) {
    const int n = static_cast<int>(el.size()), size = static_cast<int>(u.size());
    std::vector<Vector> z(n);
    std::vector<double> sLin(n);
    for (int i = 0; i < n; ++i) {
        z[i] = Vector::Zero(size);
        for (std::size_t k = 0; k < el[i].b.index.size(); ++k)
            z[i] += el[i].b.value[k] * ainv.col(el[i].b.index[k]);
        sLin[i] = el[i].b.dot(u);
    }
    active.resize(n, 0);
    for (int i = 0; i < n; ++i) {
        const auto& l = el[i].law;
        if (l.kind == LawKind::Dropper ? l.offset + l.stiffness * sLin[i] < 0.0
                                       : sLin[i] > l.offset)
            active[i] = 1;
    }
    for (int iter = 0; iter < 100; ++iter) {
        std::vector<int> set;
        for (int i = 0; i < n; ++i)
            if (active[i])
                set.push_back(i);
        const int m = static_cast<int>(set.size());
        Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, m);
        Eigen::VectorXd rhs(m);
        for (int a = 0; a < m; ++a) {
            const auto& l = el[set[a]].law;
            for (int b = 0; b < m; ++b) {
                const double g = scale * el[set[a]].b.dot(z[set[b]]);
                h(a, b) = l.kind == LawKind::Dropper ? -l.stiffness * g : l.stiffness * g;
            }
            h(a, a) += 1.0;
            rhs[a] = l.kind == LawKind::Dropper ? -l.offset - l.stiffness * sLin[set[a]]
                                                : l.stiffness * (sLin[set[a]] - l.offset);
        }
        const Eigen::VectorXd xa = m > 0 ? Eigen::VectorXd(h.lu().solve(rhs)) : Eigen::VectorXd();
        x.assign(n, 0.0);
        for (int a = 0; a < m; ++a)
            x[set[a]] = xa[a];
        bool changed = false;
        for (int i = 0; i < n; ++i) {
            double si = sLin[i];
            for (int b = 0; b < m; ++b)
                si -= scale * xa[b] * el[i].b.dot(z[set[b]]);
            const auto& l = el[i].law;
            const bool want =
                active[i] ? x[i] > 0.0
                          : (l.kind == LawKind::Dropper ? l.offset + l.stiffness * si < -1e-12
                                                        : si > l.offset + 1e-15);
            changed |= want != static_cast<bool>(active[i]);
            active[i] = want;
        }
        if (!changed) {
            for (int b = 0; b < m; ++b)
                u -= scale * xa[b] * z[set[b]];
            return;
        }
    }
    FAIL("reference iteration did not settle");
}

}  // namespace

TEST_CASE("the local active set equals the plain iteration over every element", "[core]") {
    // Two "wires" of 300 nodes interleaved (DOF 2j: contact, 2j + 1: messenger), a stiff
    // banded SPD matrix like a time step's effective matrix, droppers every 20 nodes.
    const int nodes = 300, size = 2 * nodes + 1;  // + one "head" DOF at the end
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < nodes; ++j)
        for (int w = 0; w < 2; ++w) {
            const int d = 2 * j + w;
            t.emplace_back(d, d, 50.0);
            if (j + 1 < nodes) {
                t.emplace_back(d, d + 2, -10.0);
                t.emplace_back(d + 2, d, -10.0);
            }
        }
    t.emplace_back(size - 1, size - 1, 5.0);
    // The droppers' bars are in the matrix (as in K): k·bbᵀ with b = e_messenger − e_contact.
    const double kDropper = 200.0;
    for (int j = 10; j < nodes; j += 20) {
        const int m = 2 * j + 1, c = 2 * j;
        t.emplace_back(m, m, kDropper);
        t.emplace_back(c, c, kDropper);
        t.emplace_back(m, c, -kDropper);
        t.emplace_back(c, m, -kDropper);
    }
    Eigen::SparseMatrix<double> a(size, size);
    a.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> f(a);
    REQUIRE(f.info() == Eigen::Success);
    const Eigen::MatrixXd ainv = Eigen::MatrixXd(a).inverse();
    const double scale = 1.0;
    // Influence columns by full solves, and by local substitutions (given the matrix).
    dynamics::ActiveSetSolver solver([&f](Vector& v) { v = f.solve(v); }, size, scale);
    dynamics::ActiveSetSolver local([&f](Vector& v) { v = f.solve(v); }, a, scale);

    std::vector<NonlinearElement> el;
    for (int j = 10, key = 0; j < nodes; j += 20, ++key) {
        NonlinearElement d;
        d.b.index = {2 * j + 1, 2 * j};
        d.b.value = {1.0, -1.0};
        d.law = {LawKind::Dropper, kDropper, 2.0};
        d.cacheKey = key;
        el.push_back(d);
    }
    const std::size_t nd = el.size();
    el.emplace_back();  // the contact slot
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> noise(-1.0, 1.0);
    std::vector<char> act1, act2, act3;
    std::vector<double> x1, x2, x3;
    int slackSeen = 0, contactSeen = 0;
    for (int step = 0; step < 120; ++step) {
        // The contact between nodes e and e + 1 (local coordinate ξ), weights as shape functions.
        const double pos = 40.0 + 1.7 * step;
        const int e = static_cast<int>(pos);
        const double xi = pos - e;
        NonlinearElement& c = el[nd];
        c.b.index = {size - 1, 2 * e, 2 * (e + 1)};
        c.b.value = {1.0, -(1.0 - xi), -xi};
        c.law = {LawKind::Penalty, 500.0, -0.02};
        c.cacheKey = -1;
        Vector u(size);
        for (int i = 0; i < size; ++i)
            u[i] = 0.01 * noise(gen);
        u[size - 1] = 0.05 * std::sin(0.1 * step);
        // Now and then a dropper far from the contact pushed into compression by the prediction.
        if (step % 7 == 0)
            u[2 * 250] += 0.05;
        Vector u1 = u, u2 = u, u3 = u;
        solver.solve(el, u1, act1, x1);
        referenceSolve(ainv, scale, el, u2, act2, x2);
        local.solve(el, u3, act3, x3);
        INFO("step " << step);
        REQUIRE(x1.size() == x2.size());
        REQUIRE(x3.size() == x2.size());
        for (std::size_t i = 0; i < x1.size(); ++i) {
            CHECK(x1[i] == Approx(x2[i]).margin(1e-12));
            CHECK(x3[i] == Approx(x2[i]).margin(1e-12));
        }
        CHECK((u1 - u2).cwiseAbs().maxCoeff() <= 1e-12);
        CHECK((u3 - u2).cwiseAbs().maxCoeff() <= 1e-12);
        for (std::size_t i = 0; i < nd; ++i)
            slackSeen += x1[i] > 0.0;
        contactSeen += x1[nd] > 0.0;
    }
    // The sequence exercised both kinds of element.
    CHECK(slackSeen > 5);
    CHECK(contactSeen > 5);
    // This matrix's columns decay: every one was local.
    CHECK(local.solvesDone() == 0);
    CHECK(local.localColumns() == solver.solvesDone());
}

namespace {

struct ColumnComparison {
    double largestDifference = 0.0;  // max over the columns of max|local − full| / max|full|
    int largestWindowChange = 0;     // rows by which a window's ends moved
    long localColumns = 0, fullSolves = 0;
    double meanWindow = 0.0;  // rows
};

// Every `every`-th DOF's influence column from a solver given the matrix (local where it decays)
// against the same column from a solver given the full solve only.
ColumnComparison compareColumns(const dynamics::SparseMatrix& a, int every) {
    linalg::SparseFactor f(linalg::FactorBackend::PartitionedBanded);
    REQUIRE(f.factorize(a));
    auto solve = [&f](Vector& v) { f.solveInPlace(v); };
    const int n = static_cast<int>(a.rows());
    dynamics::ActiveSetSolver local(solve, a, 1.0), full(solve, n, 1.0);
    ColumnComparison r;
    long rows = 0, count = 0;
    for (int k = 0; k < n; k += every) {
        const Vector zl = local.influenceColumn(k), zf = full.influenceColumn(k);
        const double top = zf.cwiseAbs().maxCoeff();
        r.largestDifference = std::max(r.largestDifference, (zl - zf).cwiseAbs().maxCoeff() / top);
        auto ends = [](const Vector& z) {
            int lo = 0, hi = static_cast<int>(z.size()) - 1;
            while (lo < hi && z[lo] == 0.0)
                ++lo;
            while (hi > lo && z[hi] == 0.0)
                --hi;
            return std::make_pair(lo, hi);
        };
        const auto el = ends(zl), ef = ends(zf);
        r.largestWindowChange = std::max({r.largestWindowChange, std::abs(el.first - ef.first),
                                          std::abs(el.second - ef.second)});
        rows += ef.second - ef.first + 1;
        ++count;
    }
    r.localColumns = local.localColumns();
    r.fullSolves = local.solvesDone();
    r.meanWindow = static_cast<double>(rows) / static_cast<double>(count);
    return r;
}

}  // namespace

TEST_CASE("influence columns by local substitutions equal full solves at round-off", "[core]") {
    // The EN 50318 line at the code-to-code grid (0.25 m, 9 602 DOFs) and the effective matrix
    // of a Newmark step of 0.5 ms: c0·M ≫ K, its columns decay within a few elements.
    SimulationCase c = en50318Case(300.0);
    c.solver.maxElementLength = 0.25;
    const auto st = statics::solveLineStatics(c);
    const dynamics::System sys(c, st, MassMatrix::Consistent);
    const double dt = 5e-4, c0 = 4.0 / (dt * dt), c3 = 2.0 / dt;
    dynamics::SparseMatrix keff = c0 * sys.mass() + c3 * sys.damping() + sys.stiffness();
    keff.makeCompressed();
    const ColumnComparison step = compareColumns(keff, 7);
    INFO("effective matrix: largest relative difference "
         << step.largestDifference << ", window ends moved by " << step.largestWindowChange
         << " rows, mean window " << step.meanWindow << " rows");
    CHECK(step.fullSolves == 0);
    CHECK(step.localColumns == (sys.size() + 6) / 7);
    CHECK(step.largestDifference < 1e-14);       // measured 5.4e-16
    CHECK(step.largestWindowChange <= 1);        // measured 0
    CHECK(step.meanWindow < 0.05 * sys.size());  // local indeed

    // The static stiffness K: its columns reach across spans; the solver finds that on the
    // first column and takes full solves, which are then exact.
    const ColumnComparison stat = compareColumns(sys.stiffness(), 97);
    INFO("stiffness: mean window " << stat.meanWindow << " rows, " << stat.largestDifference);
    CHECK(stat.localColumns == 0);
    CHECK(stat.fullSolves == (sys.size() + 96) / 97);
    CHECK(stat.largestDifference == 0.0);
}
