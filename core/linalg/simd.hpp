// Portable SIMD helpers for the hot kernels of a time step.
//
// CATENARIA_SIMD_CLONES marks a function to be compiled twice (x86-64 baseline and x86-64-v3:
// AVX2) with the variant chosen at load time from the CPU, so one binary runs everywhere and
// uses 256-bit registers where they exist. Elsewhere it expands to nothing. Both variants do the
// same operations in the same order, but GCC contracts a·b + c into a fused multiply-add by
// default for C++ (also under -std=c++20), which only the x86-64-v3 variant can use: results
// may differ between machines with and without AVX2 at round-off (1e-16 relative per operation).
// Code that must match another path bit for bit (nonlinear/active_set.cpp) is not cloned.
//
// The lane kernels of the split solve (linalg/lane_kernels.*) are instead compiled for each
// SimdLevel and dispatched by hand, so that a test can run every variant the CPU has.
//
// Vec4 is four doubles as one value (GCC/Clang vector extension; two SSE2 registers on the
// baseline); aligned(8) so that it may be loaded from any double array (it aliases double).
// Use it only inside function bodies: never as a parameter or return type (ABI differs by ISA).
#pragma once

namespace catenaria::linalg {

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define CATENARIA_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define CATENARIA_SIMD_CLONES
#endif

// x86-64 feature levels: Baseline (SSE2), Avx2 (x86-64-v3: AVX2, FMA), Avx512 (x86-64-v4:
// AVX-512 F/BW/DQ/VL). Other architectures only have Baseline.
enum class SimdLevel { Baseline, Avx2, Avx512 };

// The highest level this CPU (and its operating system) supports.
inline SimdLevel cpuSimdLevel() {
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)  // clang (fuzz build): baseline
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v4"))
        return SimdLevel::Avx512;
    if (__builtin_cpu_supports("x86-64-v3"))
        return SimdLevel::Avx2;
#endif
    return SimdLevel::Baseline;
}

inline const char* simdLevelName(SimdLevel s) {
    switch (s) {
        case SimdLevel::Avx512:
            return "x86-64-v4 (AVX-512)";
        case SimdLevel::Avx2:
            return "x86-64-v3 (AVX2)";
        case SimdLevel::Baseline:
            break;
    }
    return "baseline";
}

typedef double Vec4 __attribute__((vector_size(32), aligned(8)));

}  // namespace catenaria::linalg
