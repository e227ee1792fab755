// The banded solvers of a time step against Eigen's sparse LDLᵀ on SPD band matrices: the
// plain banded LDLᵀ, and the one split into 4 or 8 blocks with a Schur complement on the
// separators (partitioned_band_ldlt.hpp), including the case where the spikes do not decay,
// with the lane kernels of every instruction set this CPU has.
#include <catch2/catch.hpp>

#include <Eigen/SparseCholesky>
#include <random>

#include "dynamics/step_kernels.hpp"
#include "linalg/band_matrix.hpp"
#include "linalg/banded_ldlt.hpp"
#include "linalg/lane_kernels.hpp"
#include "linalg/partitioned_band_ldlt.hpp"
#include "linalg/sparse_factor.hpp"

using namespace catenaria;

namespace {

// SPD with half-bandwidth w: a random band (a few zero entries inside it, as a catenary has)
// plus `shift` on the diagonal (large shift: strongly dominant, small: spikes decay slowly).
Eigen::SparseMatrix<double> bandSpd(int n, int w, double shift, unsigned seed, bool lowerOnly) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Eigen::Triplet<double>> t;
    Eigen::VectorXd rowSum = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i)
        for (int j = std::max(0, i - w); j < i; ++j) {
            if ((i + 2 * j) % 5 == 0)
                continue;
            const double v = u(gen);
            t.emplace_back(i, j, v);
            if (!lowerOnly)
                t.emplace_back(j, i, v);
            rowSum[i] += std::abs(v);
            rowSum[j] += std::abs(v);
        }
    for (int i = 0; i < n; ++i)
        t.emplace_back(i, i, rowSum[i] + shift);
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(t.begin(), t.end());
    return a;
}

double relativeError(const Eigen::VectorXd& x, const Eigen::VectorXd& ref) {
    return (x - ref).norm() / ref.norm();
}

}  // namespace

TEST_CASE("the partitioned banded solve equals the sparse LDLT one", "[core][linalg]") {
    for (int w : {1, 3, 7, 9})
        for (double shift : {1e-3, 10.0})
            for (bool lower : {false, true}) {
                const int n = 4 * 16 * w + 3 * w + 37;  // just above the split threshold
                const auto a = bandSpd(n, w, shift, 11u + w, lower);
                Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ref(a);
                REQUIRE(ref.info() == Eigen::Success);
                linalg::PartitionedBandLdlt f;
                REQUIRE(f.factorize(a));
                std::mt19937 gen(5);
                std::uniform_real_distribution<double> u(-1.0, 1.0);
                for (int rep = 0; rep < 3; ++rep) {
                    Eigen::VectorXd b(n);
                    for (int i = 0; i < n; ++i)
                        b[i] = u(gen);
                    const Eigen::VectorXd x0 = ref.solve(b);
                    Eigen::VectorXd x = b;
                    f.solveInPlace(x);
                    INFO("w " << w << ", shift " << shift << ", lower " << lower);
                    CHECK(relativeError(x, x0) < 1e-12);
                    // A unit vector on a separator row and on a block's first row.
                    for (int i : {n / 4, n / 4 + 1, 0, n - 1}) {
                        Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
                        e[i] = 1.0;
                        const Eigen::VectorXd z0 = ref.solve(e);
                        f.solveInPlace(e);
                        CHECK(relativeError(e, z0) < 1e-12);
                    }
                }
            }
}

TEST_CASE(
    "the split banded solve equals the plain banded one for every lane count and "
    "instruction set",
    "[core][linalg]") {
    // The levels up to this CPU's are run (a machine without AVX-512 skips that variant: the
    // message below says which ran).
    const auto top = linalg::cpuSimdLevel();
    WARN("lane kernels run for: baseline"
         << (top >= linalg::SimdLevel::Avx2 ? ", x86-64-v3 (AVX2)" : "")
         << (top >= linalg::SimdLevel::Avx512 ? ", x86-64-v4 (AVX-512)" : ""));
    std::mt19937 gen(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int w = 1; w <= 9; ++w)  // 1 … 8 unrolled, 9 the generic kernels
        for (int lanes : linalg::kLaneCounts)
            // Blocks of 16·w rows, the last one longer or shorter than the others (n not a
            // multiple of the lanes), and a strongly dominant / slowly decaying matrix.
            for (int extra : {0, 1, lanes + 3, 5 * w + 2})
                for (double shift : {1e-3, 10.0}) {
                    const int n = lanes * 16 * w + (lanes - 1) * w + extra;
                    const auto a = bandSpd(n, w, shift, 100u * w + extra, extra % 2 == 1);
                    linalg::BandedLdlt ref;
                    REQUIRE(ref.factorize(a));
                    linalg::PartitionedBandLdlt f;
                    REQUIRE(f.factorize(a, lanes));
                    REQUIRE(f.lanes() == lanes);
                    Eigen::VectorXd b(n), d(n), q(n);
                    for (int i = 0; i < n; ++i) {
                        b[i] = u(gen);
                        d[i] = u(gen);
                        q[i] = u(gen);
                    }
                    Eigen::VectorXd x0 = b;
                    ref.solveInPlace(x0);
                    const Eigen::VectorXd xdq0 = x0 + d.cwiseProduct(q);
                    for (int level = 0; level <= static_cast<int>(top); ++level) {
                        f.forceSimdLevel(static_cast<linalg::SimdLevel>(level));
                        INFO("w " << w << ", lanes " << lanes << ", n " << n << ", shift " << shift
                                  << ", " << linalg::simdLevelName(f.simdLevel()));
                        REQUIRE(static_cast<int>(f.simdLevel()) == level);
                        Eigen::VectorXd x = b;
                        f.solveInPlace(x);
                        CHECK(relativeError(x, x0) < 1e-12);
                        Eigen::VectorXd xdq = b;
                        f.solveInPlace(xdq, d, q);
                        CHECK(relativeError(xdq, xdq0) < 1e-12);
                        // Unit vectors on the first separator row, on the last row of the
                        // block above it, and on the first and last rows.
                        const int len = (n - (lanes - 1) * w + lanes - 1) / lanes;
                        for (int i : {len, len - 1, 0, n - 1}) {
                            Eigen::VectorXd e = Eigen::VectorXd::Zero(n), e0;
                            e[i] = 1.0;
                            e0 = e;
                            ref.solveInPlace(e0);
                            f.solveInPlace(e);
                            CHECK(relativeError(e, e0) < 1e-12);
                        }
                    }
                }
}

TEST_CASE("the sparse factor adds d∘q to the solution for every backend", "[core][linalg]") {
    const int n = 1500;
    const auto a = bandSpd(n, 5, 1.0, 23u, false);
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    const Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 0.5, -0.25);
    const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, 3.0, 1.0);
    linalg::BandedLdlt ref;
    REQUIRE(ref.factorize(a));
    Eigen::VectorXd x0 = b;
    ref.solveInPlace(x0);
    x0 += d.cwiseProduct(q);
    for (auto backend : {linalg::FactorBackend::PartitionedBanded, linalg::FactorBackend::Banded,
                         linalg::FactorBackend::EigenNatural, linalg::FactorBackend::Cholmod}) {
        linalg::SparseFactor f(backend);
        REQUIRE(f.factorize(a));
        Eigen::VectorXd x = b;
        f.solveInPlace(x, d, q);
        INFO(linalg::backendName(backend));
        CHECK(relativeError(x, x0) < 1e-12);
    }
}

TEST_CASE("the split solve takes 8 lanes where they were measured faster", "[core][linalg]") {
    using linalg::PartitionedBandLdlt;
    using linalg::SimdLevel;
    CHECK(PartitionedBandLdlt::lanesFor(4802, 5, SimdLevel::Avx512) == 8);
    CHECK(PartitionedBandLdlt::lanesFor(4802, 5, SimdLevel::Avx2) == 8);
    CHECK(PartitionedBandLdlt::lanesFor(4802, 5, SimdLevel::Baseline) == 4);
    CHECK(PartitionedBandLdlt::lanesFor(2000, 5, SimdLevel::Avx512) == 4);  // blocks < 64·w
    PartitionedBandLdlt f;
    REQUIRE(f.factorize(bandSpd(4802, 5, 1.0, 29u, false)));
    CHECK(f.lanes() == PartitionedBandLdlt::lanesFor(4802, 5, linalg::cpuSimdLevel()));
}

TEST_CASE("the partitioned banded solve declines small and indefinite matrices", "[core][linalg]") {
    linalg::PartitionedBandLdlt f;
    CHECK_FALSE(f.factorize(bandSpd(100, 7, 1.0, 3u, false)));      // blocks too short to split
    CHECK_FALSE(f.factorize(bandSpd(2000, 7, 1.0, 3u, false), 5));  // no kernels for 5 lanes
    auto a = bandSpd(2000, 7, 1.0, 3u, false);
    a.coeffRef(1500, 1500) = -1.0;
    CHECK_FALSE(f.factorize(a));
    linalg::SparseFactor s(linalg::FactorBackend::PartitionedBanded);
    CHECK_FALSE(s.factorize(a));
}

TEST_CASE("the band product equals the sparse one", "[core][linalg]") {
    for (int w : {0, 2, 7, 11}) {
        const auto a = bandSpd(300, w, 1.0, 7u, false);
        const linalg::BandMatrix band(a);
        Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(300, -1.0, 2.0), y, z = x;
        band.multiply(x, y);
        CHECK(relativeError(y, a * x) < 1e-14);
        band.multiplyAdd(x, z);
        CHECK(relativeError(z, x + a * x) < 1e-14);
    }
}

TEST_CASE("the product by stored diagonals equals the sparse one", "[core][linalg]") {
    for (int w : {0, 1, 5, 9})
        for (bool lower : {false, true}) {
            const int n = 203;
            auto a = bandSpd(n, w, 1.0, 9u + w, lower);
            a.coeffRef(n - 1, 0) = 0.0;  // a stored zero far off the band
            const Eigen::SparseMatrix<double> full =
                lower ? Eigen::SparseMatrix<double>(a.selfadjointView<Eigen::Lower>()) : a;
            const dynamics::SymmetricDiagonals d(a);
            const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
            const Eigen::VectorXd f = Eigen::VectorXd::LinSpaced(n, 3.0, 0.5);
            Eigen::VectorXd y;
            d.multiplyAdd(f, x, y);
            INFO("w " << w << ", lower " << lower);
            CHECK(relativeError(y, f + full * x) < 1e-14);
        }
}

namespace {

Eigen::VectorXd randomVector(int n, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i)
        v[i] = u(gen);
    return v;
}

double maxRelativeDifference(const Eigen::VectorXd& x, const Eigen::VectorXd& ref) {
    return (x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("the fused central-difference step equals the plain formula", "[core][dynamics]") {
    const int n = 1031;  // several tiles and a short last one
    const auto k = bandSpd(n, 6, 1.0, 31u, false);
    Eigen::SparseMatrix<double> extra(n, n);
    extra.insert(n - 2, n - 1) = 3.0;
    extra.insert(n - 1, n - 2) = 3.0;
    extra.insert(n - 1, n - 1) = -1.0;
    const dynamics::SymmetricDiagonals negK(-k);
    const dynamics::SparseEntries negExtra(-extra);
    const Eigen::VectorXd f = randomVector(n, 7), fnl = randomVector(n, 8),
                          beta = randomVector(n, 9).cwiseAbs() * 1e-3,
                          alpha = randomVector(n, 10).cwiseAbs(),
                          invM = randomVector(n, 11).cwiseAbs() + Eigen::VectorXd::Ones(n);
    const double dt = 1e-4;
    Eigen::VectorXd u = randomVector(n, 12), v = randomVector(n, 13), a(n);
    const Eigen::VectorXd r = f - fnl - k * (u + beta.cwiseProduct(v)) - extra * v;
    const Eigen::VectorXd a0 = r.cwiseProduct(invM) - alpha.cwiseProduct(v);
    const Eigen::VectorXd v0 = v + dt * a0, u0 = u + dt * v0;
    Eigen::VectorXd w;
    std::vector<double> saved;
    dynamics::centralDifferenceStep(negK, negExtra, f, fnl, beta, alpha, invM, dt, w, saved, u, v,
                                    a);
    CHECK(maxRelativeDifference(a, a0) <= 1e-13);
    CHECK(maxRelativeDifference(v, v0) <= 1e-13);
    CHECK(maxRelativeDifference(u, u0) <= 1e-13);
}

TEST_CASE("the product by periodic stored diagonals is the row-by-row product bit for bit",
          "[core][dynamics]") {
    // A catenary-like mass: four DOFs per node, rows repeating with period four (elements of
    // equal length) except near a few "droppers", and one diagonal with only two entries.
    const int nodes = 400, n = 4 * nodes + 3;
    std::vector<Eigen::Triplet<double>> t;
    auto add = [&](int i, int j, double v) {
        t.emplace_back(i, j, v);
        if (i != j)
            t.emplace_back(j, i, v);
    };
    for (int i = 0; i < n; ++i) {
        const double h = (i / 4) % 37 == 5 ? 0.7 : 1.0;  // a shorter element now and then
        add(i, i, 2.0 * h + 0.1 * (i % 4));
        if (i + 4 < n)
            add(i + 4, i, 0.5 * h - 0.05 * (i % 4));
        if (i % 2 == 0 && i + 5 < n)
            add(i + 5, i, 0.01 * h);
        if (i % 2 == 1 && i + 3 < n)
            add(i + 3, i, -0.01 * h);
    }
    add(802, 800, 0.125);  // a lone coupling at offset 2
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(t.begin(), t.end());
    const dynamics::SymmetricDiagonals d(a);
    CHECK(d.repeatingRows() > 0.8 * n);
    CHECK(d.separateEntries() == 2);
    CHECK(d.diagonals() == 4);  // offsets 0, 3, 4, 5
    const Eigen::VectorXd x = randomVector(n, 51), f = randomVector(n, 52);
    Eigen::VectorXd y;
    d.multiplyAdd(f, x, y);
    CHECK(relativeError(y, f + a * x) < 1e-15);
    // Row by row the product takes the plain path for every row (no block of 32).
    Eigen::VectorXd rows(n);
    for (int i = 0; i < n; ++i)
        d.multiplyAddRows(f.data() + i, x.data(), rows.data() + i, i, i + 1);
    CHECK(rows == y);
}

TEST_CASE("the Newmark predictors with pq as runs equal those with pq as a vector",
          "[core][dynamics]") {
    const int n = 1031;
    const Eigen::VectorXd u = randomVector(n, 61), v = randomVector(n, 62), a = randomVector(n, 63);
    const double c[6] = {1.6e7, 4e3, 1.0, 4e3, 1.0, 0.0};
    // One run, two (catenary and pantographs), and a vector that changes at every row.
    Eigen::VectorXd two = Eigen::VectorXd::Constant(n, -0.37);
    two.tail(9).setConstant(1.5);
    for (const Eigen::VectorXd& pq :
         {Eigen::VectorXd(Eigen::VectorXd::Constant(n, 0.25)), two, randomVector(n, 64)}) {
        const dynamics::Runs runs(pq);
        Eigen::VectorXd p, q, p2, q2;
        dynamics::newmarkPredictors(c, u, v, a, pq, p, q);
        dynamics::newmarkPredictors(c, u, v, a, runs, p2, q2);
        CHECK(runs.start.back() == n);
        CHECK(p2 == p);
        CHECK(q2 == q);
    }
    CHECK(dynamics::Runs(two).value.size() == 2);
}
