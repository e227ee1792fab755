#include "linalg/lane_kernels.hpp"

#include <algorithm>
#include <cstddef>

namespace catenaria::linalg {
namespace {

// Hardware-width vectors (SSE2, AVX2, AVX-512); a row of P lanes is P / width of them.
typedef double Vec2 __attribute__((vector_size(16), aligned(8)));
typedef double Vec8 __attribute__((vector_size(64), aligned(8)));

#define CATENARIA_AT(V, ptr) (*reinterpret_cast<V*>(ptr))
#define CATENARIA_CAT(V, ptr) (*reinterpret_cast<const V*>(ptr))

// 4×4 transpose: rows v[0 … 3] in, columns out (its own inverse).
[[gnu::always_inline]] inline void transpose4(Vec4* v) {
    const Vec4 t0 = __builtin_shufflevector(v[0], v[1], 0, 4, 2, 6);
    const Vec4 t1 = __builtin_shufflevector(v[0], v[1], 1, 5, 3, 7);
    const Vec4 t2 = __builtin_shufflevector(v[2], v[3], 0, 4, 2, 6);
    const Vec4 t3 = __builtin_shufflevector(v[2], v[3], 1, 5, 3, 7);
    v[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    v[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    v[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    v[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

template <int P>
[[gnu::always_inline]] inline int commonCount(const int* count) {
    int c = count[0];
    for (int p = 1; p < P; ++p)
        c = std::min(c, count[p]);
    return c;
}

// Rows r … r+3 of every block, read from the global vector, as lane rows out[i][0 … NV): four
// rows of four blocks per 4×4 register transpose, then regrouped into the vectors V.
template <class V, int P>
[[gnu::always_inline]] inline void loadFourRows(double* const* block, int r,
                                                V (*out)[P / (sizeof(V) / sizeof(double))]) {
    constexpr int S = sizeof(V) / sizeof(double);
    Vec4 quad[P / 4][4];
#pragma GCC unroll 4
    for (int k = 0; k < P / 4; ++k) {
        for (int i = 0; i < 4; ++i)
            quad[k][i] = CATENARIA_CAT(Vec4, block[4 * k + i] + r);
        transpose4(quad[k]);
    }
#pragma GCC unroll 4
    for (int i = 0; i < 4; ++i) {
        if constexpr (S == 4) {
            for (int k = 0; k < P / 4; ++k)
                out[i][k] = quad[k][i];
        } else if constexpr (S == 8) {
            for (int v = 0; v < P / 8; ++v)
                out[i][v] = __builtin_shufflevector(quad[2 * v][i], quad[2 * v + 1][i], 0, 1, 2, 3,
                                                    4, 5, 6, 7);
        } else {
            static_assert(S == 2);
            for (int k = 0; k < P / 4; ++k) {
                out[i][2 * k] = __builtin_shufflevector(quad[k][i], quad[k][i], 0, 1);
                out[i][2 * k + 1] = __builtin_shufflevector(quad[k][i], quad[k][i], 2, 3);
            }
        }
    }
}

// One forward row: t (b_r on entry) −= Σ_k L(r, r − W + k) t_{r−W+k}, stored to y row r; the
// window moves on by one row.
template <class V, int P, int W>
[[gnu::always_inline]] inline void forwardRow(const double* __restrict l, double* __restrict y,
                                              int r, V* t,
                                              V (*win)[P / (sizeof(V) / sizeof(double))]) {
    constexpr int S = sizeof(V) / sizeof(double);
    constexpr int NV = P / S;
    const double* lr = l + static_cast<std::size_t>(r) * W * P;
    double* yr = y + static_cast<std::size_t>(r) * P;
#pragma GCC unroll 16
    for (int k = 0; k < W; ++k)
#pragma GCC unroll 8
        for (int v = 0; v < NV; ++v)
            t[v] -= CATENARIA_CAT(V, lr + k * P + v * S) * win[k][v];
#pragma GCC unroll 8
    for (int v = 0; v < NV; ++v) {
        CATENARIA_AT(V, yr + v * S) = t[v];
#pragma GCC unroll 16
        for (int k = 0; k + 1 < W; ++k)
            win[k][v] = win[k + 1][v];
        win[W - 1][v] = t[v];
    }
}

// L D Lᵀ y = b in every lane, b read from the blocks' rows of the global vector and y in lane
// layout. V: the hardware vector, P lanes, NV = P/width vectors per row. Forward, row r:
// t = b_r − Σ_k L(r, r − W + k) t_{r−W+k}, the oldest row first and the row just computed last,
// so the chain from one row to the next is one multiply-add. Backward (Lᵀ row by row):
// y_r = t_r / D_r − Σ_j L(r + j, r) y_{r+j}, the farthest row first. The W rows a row needs are
// kept in registers (`win`): through memory, each link of the chain would also wait for the
// store to reach the next load. The forward pass reads b itself, four rows at a time through a
// register transpose, while all blocks have those rows; the rest are gathered into y first.
template <class V, int P, int W>
[[gnu::always_inline]] inline void substitute(const LaneSolveArgs& a) {
    constexpr int S = sizeof(V) / sizeof(double);
    constexpr int NV = P / S;
    static_assert(NV * S == P);
    const double* __restrict l = a.l;
    const double* __restrict invD = a.invD;
    double* __restrict y = a.y;
    const int len = a.len;
    const int fused = commonCount<P>(a.count) / 4 * 4;
    for (int p = 0; p < P; ++p)
        for (int q = fused; q < len; ++q)
            y[static_cast<std::size_t>(q) * P + p] = q < a.count[p] ? a.block[p][q] : 0.0;
    V win[W][NV];
#pragma GCC unroll 16
    for (int k = 0; k < W; ++k)
#pragma GCC unroll 8
        for (int v = 0; v < NV; ++v)
            win[k][v] = V{};
    int r = 0;
    for (; r < fused; r += 4) {
        V in[4][NV];
        loadFourRows<V, P>(a.block, r, in);
#pragma GCC unroll 4
        for (int i = 0; i < 4; ++i)
            forwardRow<V, P, W>(l, y, r + i, in[i], win);
    }
    for (; r < len; ++r) {
        V t[NV];
#pragma GCC unroll 8
        for (int v = 0; v < NV; ++v)
            t[v] = CATENARIA_CAT(V, y + static_cast<std::size_t>(r) * P + v * S);
        forwardRow<V, P, W>(l, y, r, t, win);
    }
#pragma GCC unroll 16
    for (int k = 0; k < W; ++k)
#pragma GCC unroll 8
        for (int v = 0; v < NV; ++v)
            win[k][v] = V{};
    for (r = len - 1; r >= 0; --r) {
        double* yr = y + static_cast<std::size_t>(r) * P;
        V t[NV];
#pragma GCC unroll 8
        for (int v = 0; v < NV; ++v)
            t[v] = CATENARIA_CAT(V, yr + v * S) *
                   CATENARIA_CAT(V, invD + static_cast<std::size_t>(r) * P + v * S);
#pragma GCC unroll 16
        for (int j = W; j >= 1; --j)
#pragma GCC unroll 8
            for (int v = 0; v < NV; ++v)
                t[v] -= CATENARIA_CAT(
                            V, l + (static_cast<std::size_t>(r + j) * W + (W - j)) * P + v * S) *
                        win[j - 1][v];
#pragma GCC unroll 8
        for (int v = 0; v < NV; ++v) {
            CATENARIA_AT(V, yr + v * S) = t[v];
#pragma GCC unroll 16
            for (int j = W - 1; j >= 1; --j)
                win[j][v] = win[j - 1][v];
            win[0][v] = t[v];
        }
    }
}

// The same for any w, one lane at a time (the terms in the same order).
template <int P>
[[gnu::always_inline]] inline void substituteGeneric(const double* l, const double* invD, double* y,
                                                     int len, int w) {
    for (int r = 0; r < len; ++r)
        for (int p = 0; p < P; ++p) {
            double t = y[static_cast<std::size_t>(r) * P + p];
            for (int k = std::max(0, w - r); k < w; ++k)
                t -= l[(static_cast<std::size_t>(r) * w + k) * P + p] *
                     y[static_cast<std::size_t>(r - w + k) * P + p];
            y[static_cast<std::size_t>(r) * P + p] = t;
        }
    for (int r = len - 1; r >= 0; --r)
        for (int p = 0; p < P; ++p) {
            double t =
                y[static_cast<std::size_t>(r) * P + p] * invD[static_cast<std::size_t>(r) * P + p];
            for (int j = std::min(w, len - 1 - r); j >= 1; --j)
                t -= l[(static_cast<std::size_t>(r + j) * w + (w - j)) * P + p] *
                     y[static_cast<std::size_t>(r + j) * P + p];
            y[static_cast<std::size_t>(r) * P + p] = t;
        }
}

// Global layout → lanes: four rows of four blocks per round through a register transpose;
// rows past a block's count are the padding's zero right-hand side.
template <int P>
[[gnu::always_inline]] inline void gather(const LaneSolveArgs& a) {
    const int common = commonCount<P>(a.count);
    int r = 0;
    for (; r + 4 <= common; r += 4)
#pragma GCC unroll 4
        for (int p0 = 0; p0 < P; p0 += 4) {
            Vec4 v[4];
            for (int i = 0; i < 4; ++i)
                v[i] = CATENARIA_CAT(Vec4, a.block[p0 + i] + r);
            transpose4(v);
            for (int i = 0; i < 4; ++i)
                CATENARIA_AT(Vec4, a.y + static_cast<std::size_t>(r + i) * P + p0) = v[i];
        }
    for (int p = 0; p < P; ++p)
        for (int q = r; q < a.len; ++q)
            a.y[static_cast<std::size_t>(q) * P + p] = q < a.count[p] ? a.block[p][q] : 0.0;
}

// Lanes → global layout, + d∘q when AddProduct.
template <int P, bool AddProduct>
[[gnu::always_inline]] inline void scatter(const LaneSolveArgs& a) {
    const int common = commonCount<P>(a.count);
    int r = 0;
    for (; r + 4 <= common; r += 4)
#pragma GCC unroll 4
        for (int p0 = 0; p0 < P; p0 += 4) {
            Vec4 v[4];
            for (int i = 0; i < 4; ++i)
                v[i] = CATENARIA_CAT(Vec4, a.y + static_cast<std::size_t>(r + i) * P + p0);
            transpose4(v);
            for (int i = 0; i < 4; ++i) {
                if constexpr (AddProduct)
                    v[i] +=
                        CATENARIA_CAT(Vec4, a.d[p0 + i] + r) * CATENARIA_CAT(Vec4, a.q[p0 + i] + r);
                CATENARIA_AT(Vec4, a.block[p0 + i] + r) = v[i];
            }
        }
    for (int p = 0; p < P; ++p)
        for (int q = r; q < a.count[p]; ++q) {
            double x = a.y[static_cast<std::size_t>(q) * P + p];
            if constexpr (AddProduct)
                x += a.d[p][q] * a.q[p][q];
            a.block[p][q] = x;
        }
}

// y_r −= Σ_c Z(r, c) ⊙ X_c over `rows` rows from y0, X_c the lane vector of column c.
template <class V, int P, int W>
[[gnu::always_inline]] inline void correctRows(const double* __restrict z,
                                               const double* __restrict x, double* __restrict y0,
                                               int rows) {
    constexpr int S = sizeof(V) / sizeof(double);
    constexpr int NV = P / S;
    V xv[W][NV];
#pragma GCC unroll 16
    for (int c = 0; c < W; ++c)
#pragma GCC unroll 8
        for (int v = 0; v < NV; ++v)
            xv[c][v] = CATENARIA_CAT(V, x + c * P + v * S);
    for (int r = 0; r < rows; ++r) {
        double* yr = y0 + static_cast<std::size_t>(r) * P;
        const double* zr = z + static_cast<std::size_t>(r) * W * P;
#pragma GCC unroll 8
        for (int v = 0; v < NV; ++v) {
            V t = CATENARIA_CAT(V, yr + v * S);
#pragma GCC unroll 16
            for (int c = 0; c < W; ++c)
                t -= CATENARIA_CAT(V, zr + c * P + v * S) * xv[c][v];
            CATENARIA_AT(V, yr + v * S) = t;
        }
    }
}

template <class V, int P, int W>
[[gnu::always_inline]] inline void correctBlocks(const LaneSolveArgs& a) {
    // The separator values above and below each block as lane vectors, column c at c·P.
    alignas(64) double above[W * P], below[W * P];
    for (int c = 0; c < W; ++c)
        for (int p = 0; p < P; ++p) {
            above[c * P + p] = p > 0 ? a.xs[(p - 1) * W + c] : 0.0;
            below[c * P + p] = p + 1 < P ? a.xs[p * W + c] : 0.0;
        }
    correctRows<V, P, W>(a.zTop, above, a.y, a.top);
    correctRows<V, P, W>(a.zBottom, below, a.y + static_cast<std::size_t>(a.len - a.bottom) * P,
                         a.bottom);
}

// The same for any w.
template <int P>
[[gnu::always_inline]] inline void correctBlocksGeneric(const LaneSolveArgs& a) {
    const int w = a.w;
    for (int r = 0; r < a.top; ++r)
        for (int c = 0; c < w; ++c)
            for (int p = 1; p < P; ++p)
                a.y[static_cast<std::size_t>(r) * P + p] -=
                    a.zTop[(static_cast<std::size_t>(r) * w + c) * P + p] * a.xs[(p - 1) * w + c];
    const std::size_t b0 = static_cast<std::size_t>(a.len - a.bottom) * P;
    for (int r = 0; r < a.bottom; ++r)
        for (int c = 0; c < w; ++c)
            for (int p = 0; p + 1 < P; ++p)
                a.y[b0 + static_cast<std::size_t>(r) * P + p] -=
                    a.zBottom[(static_cast<std::size_t>(r) * w + c) * P + p] * a.xs[p * w + c];
}

template <class V, int P>
[[gnu::always_inline]] inline void blockSolvesFor(const LaneSolveArgs& a) {
    switch (a.w) {
        case 1:
            return substitute<V, P, 1>(a);
        case 2:
            return substitute<V, P, 2>(a);
        case 3:
            return substitute<V, P, 3>(a);
        case 4:
            return substitute<V, P, 4>(a);
        case 5:
            return substitute<V, P, 5>(a);
        case 6:
            return substitute<V, P, 6>(a);
        case 7:
            return substitute<V, P, 7>(a);
        case 8:
            return substitute<V, P, 8>(a);
        default:
            gather<P>(a);
            return substituteGeneric<P>(a.l, a.invD, a.y, a.len, a.w);
    }
}

template <class V, int P>
[[gnu::always_inline]] inline void finishSolveFor(const LaneSolveArgs& a) {
    // x_S = S⁻¹ r_S, column by column (independent multiply-adds down each column).
    const int ns = a.ns, w = a.w;
    for (int i = 0; i < ns; ++i)
        a.xs[i] = 0.0;
    for (int j = 0; j < ns; ++j) {
        const double rj = a.rs[j];
        const double* col = a.schurInverse + static_cast<std::size_t>(j) * ns;
        for (int i = 0; i < ns; ++i)
            a.xs[i] += col[i] * rj;
    }
    switch (w) {
        case 1:
            correctBlocks<V, P, 1>(a);
            break;
        case 2:
            correctBlocks<V, P, 2>(a);
            break;
        case 3:
            correctBlocks<V, P, 3>(a);
            break;
        case 4:
            correctBlocks<V, P, 4>(a);
            break;
        case 5:
            correctBlocks<V, P, 5>(a);
            break;
        case 6:
            correctBlocks<V, P, 6>(a);
            break;
        case 7:
            correctBlocks<V, P, 7>(a);
            break;
        case 8:
            correctBlocks<V, P, 8>(a);
            break;
        default:
            correctBlocksGeneric<P>(a);
    }
    if (a.d)
        scatter<P, true>(a);
    else
        scatter<P, false>(a);
}

using LaneFn = void (*)(const LaneSolveArgs&);

// V by level and lane count: the widest hardware vector that fits a row.
#define CATENARIA_LANE_VARIANT(NAME, ATTR, V, P)          \
    ATTR void blockSolves##NAME(const LaneSolveArgs& a) { \
        blockSolvesFor<V, P>(a);                          \
    }                                                     \
    ATTR void finishSolve##NAME(const LaneSolveArgs& a) { \
        finishSolveFor<V, P>(a);                          \
    }

CATENARIA_LANE_VARIANT(4Baseline, , Vec2, 4)
CATENARIA_LANE_VARIANT(8Baseline, , Vec2, 8)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)  // clang (fuzz build): baseline
#define CATENARIA_V3 __attribute__((target("arch=x86-64-v3")))
#define CATENARIA_V4 __attribute__((target("arch=x86-64-v4")))
CATENARIA_LANE_VARIANT(4Avx2, CATENARIA_V3, Vec4, 4)
CATENARIA_LANE_VARIANT(8Avx2, CATENARIA_V3, Vec4, 8)
CATENARIA_LANE_VARIANT(4Avx512, CATENARIA_V4, Vec4, 4)
CATENARIA_LANE_VARIANT(8Avx512, CATENARIA_V4, Vec8, 8)
#define CATENARIA_LEVEL_ROW(F)                            \
    {F##4Baseline, F##8Baseline}, {F##4Avx2, F##8Avx2}, { \
        F##4Avx512, F##8Avx512                            \
    }
#else
#define CATENARIA_LEVEL_ROW(F)                                    \
    {F##4Baseline, F##8Baseline}, {F##4Baseline, F##8Baseline}, { \
        F##4Baseline, F##8Baseline                                \
    }
#endif

int laneIndex(int lanes) {
    return lanes == 4 ? 0 : 1;
}

}  // namespace

void blockSolves(const LaneSolveArgs& a, SimdLevel level) {
    static const LaneFn table[3][2] = {CATENARIA_LEVEL_ROW(blockSolves)};
    table[static_cast<int>(level)][laneIndex(a.lanes)](a);
}

void finishSolve(const LaneSolveArgs& a, SimdLevel level) {
    static const LaneFn table[3][2] = {CATENARIA_LEVEL_ROW(finishSolve)};
    table[static_cast<int>(level)][laneIndex(a.lanes)](a);
}

}  // namespace catenaria::linalg
