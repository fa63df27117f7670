#pragma once
// Run-time CPU checks for the few loops of core/src/features that have an
// AVX2 variant (fast_hessian.cpp, float_dot_products.cpp). The project is built
// for the baseline target; a variant is a function with a `target` attribute,
// called only where these say the CPU has the instructions.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SRS_X86_DISPATCH 1
#else
#define SRS_X86_DISPATCH 0
#endif

namespace srs::detail {

/// AVX2 (checked once).
[[nodiscard]] inline bool cpuHasAvx2() noexcept {
#if SRS_X86_DISPATCH
    static const bool has = __builtin_cpu_supports("avx2") != 0;
    return has;
#else
    return false;
#endif
}

/// AVX2 and FMA (checked once).
[[nodiscard]] inline bool cpuHasAvx2Fma() noexcept {
#if SRS_X86_DISPATCH
    static const bool has = cpuHasAvx2() && __builtin_cpu_supports("fma") != 0;
    return has;
#else
    return false;
#endif
}

}  // namespace srs::detail
