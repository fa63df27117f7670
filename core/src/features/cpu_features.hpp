#pragma once
// Run-time CPU checks for the few loops of core/src/features that have an AVX2
// variant (fast_hessian.cpp, float_dot_products.cpp, surf_descriptor_avx2.cpp) or
// an AVX-512 one (float_dot_products.cpp, descriptor_matcher.cpp). The project is
// built for the baseline target; a variant is a function with a `target`
// attribute, called only where these say the CPU has the instructions.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SRS_X86_DISPATCH 1
#else
#define SRS_X86_DISPATCH 0
#endif

#include <cstdlib>
#include <string_view>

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

/// Whether SRS_NO_AVX512 is set to something other than "" or "0".
[[nodiscard]] inline bool noAvx512Requested() noexcept {
    const char* value = std::getenv("SRS_NO_AVX512");  // NOLINT(concurrency-mt-unsafe): read once
    return value != nullptr && *value != '\0' && std::string_view(value) != "0";
}

/// AVX-512 Foundation (checked once). SRS_NO_AVX512=1 in the environment says no, so
/// that the AVX2 kernels can be timed and tested on a CPU that has both.
[[nodiscard]] inline bool cpuHasAvx512() noexcept {
#if SRS_X86_DISPATCH
    static const bool has =
        cpuHasAvx2Fma() && __builtin_cpu_supports("avx512f") != 0 && !noAvx512Requested();
    return has;
#else
    return false;
#endif
}

}  // namespace srs::detail
