// The block solves of the split banded solve (partitioned_band_ldlt.hpp), all lanes at once.
//
// Lane p holds block p; entry e of every block is stored side by side (e·lanes + p), so one row
// of all blocks is one SIMD value (or two or four registers of a narrower instruction set) and the
// chain of a substitution is len rows long instead of lanes·len. The solve is two calls around the
// small separator system: blockSolves() gathers the right-hand side of every block from the global
// vector and solves L D Lᵀ y = b per lane; the caller forms r_S = b_S − A_SB y; finishSolve()
// takes x_S = S⁻¹ r_S, corrects the blocks by their spikes (x_B = y − Z x_S) and writes them
// back to the global vector, + d∘q when asked.
//
// Compiled for every SimdLevel on x86-64 (the baseline elsewhere) and dispatched by hand; the
// variants do the same operations in the same order, but only Avx2/Avx512 may fuse a·b + c
// (simd.hpp), so results agree to round-off, not bit for bit.
#pragma once

#include "linalg/simd.hpp"

namespace catenaria::linalg {

// Lane counts the kernels are compiled for (16 was measured too, docs/performance.md session 5:
// slower than 8 up to 20 000 unknowns, no faster beyond).
inline constexpr int kLaneCounts[] = {4, 8};
inline constexpr int kMaxLanes = 8;

struct LaneSolveArgs {
    int lanes = 4;  // P, one of kLaneCounts
    int w = 1;      // half-bandwidth of every block (≥ 1); 1 … 8 unrolled, wider generic
    int len = 0;    // rows per lane (the longest block; shorter ones padded with identity rows)
    // ((r·w + k)·P + p): L_p(r, r − w + k), zero where r − w + k < 0; (len + w)·w·P entries,
    // the last w rows zero (the backward pass reads below the last row).
    const double* l = nullptr;
    const double* invD = nullptr;  // (r·P + p): 1 / D_p(r)
    double* y = nullptr;           // len·P scratch: the blocks' solution in lane layout
    // Per lane: the block's rows in the global vector (count[p] ≤ len of them), overwritten with
    // x (+ d∘q); d, q: the same rows of d and q, or null for none.
    double* const* block = nullptr;
    const int* count = nullptr;
    const double* const* d = nullptr;
    const double* const* q = nullptr;
    // The separators: ns = (P − 1)·w unknowns, separator g·w + c the c-th row between blocks g
    // and g + 1. schurInverse: S⁻¹, ns × ns column-major; rs: r_S (in); xs: x_S (out).
    int ns = 0;
    const double* schurInverse = nullptr;
    const double* rs = nullptr;
    double* xs = nullptr;
    // The spikes as two panels in lane layout, ((r·w + c)·P + p): zTop row r (< top) is column
    // c of the separator above block p (zero for p = 0); zBottom row r (< bottom) is block row
    // len − bottom + r of column c of the separator below block p (zero for p = P − 1).
    int top = 0, bottom = 0;
    const double* zTop = nullptr;
    const double* zBottom = nullptr;
};

// y = A_B⁻¹ b_B, every block at once, with the kernels of `level` (the CPU must support it).
void blockSolves(const LaneSolveArgs& a, SimdLevel level);
// x_S = S⁻¹ r_S, x_B = y − Z x_S (+ d∘q) written back to the blocks' rows of the global vector.
void finishSolve(const LaneSolveArgs& a, SimdLevel level);

}  // namespace catenaria::linalg
