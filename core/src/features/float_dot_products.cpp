#include "float_dot_products.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "cpu_features.hpp"

#if SRS_X86_DISPATCH
#include <immintrin.h>
#endif

namespace srs::detail {
namespace {

constexpr int kPanel = 16;  // columns of the product per panel (two AVX registers)

#if SRS_X86_DISPATCH
// kRows rows of A against one panel: kRows x 16 dot products in 2 kRows
// registers, one FMA per register and k.
template <int kRows>
__attribute__((target("avx2,fma"))) inline void panelKernel(const float* a, int dims,
                                                            const float* panel, float* out,
                                                            int outStride, int columns) {
    __m256 acc[2 * kRows];  // NOLINT(*-avoid-c-arrays): std::array drops the vector alignment
    for (auto& v : acc) {
        v = _mm256_setzero_ps();
    }
    for (int k = 0; k < dims; ++k) {
        const __m256 b0 = _mm256_load_ps(panel + static_cast<std::ptrdiff_t>(k) * kPanel);
        const __m256 b1 = _mm256_load_ps(panel + static_cast<std::ptrdiff_t>(k) * kPanel + 8);
        for (int r = 0; r < kRows; ++r) {
            const __m256 x = _mm256_broadcast_ss(a + static_cast<std::ptrdiff_t>(r) * dims + k);
            acc[2 * r] = _mm256_fmadd_ps(x, b0, acc[2 * r]);
            acc[2 * r + 1] = _mm256_fmadd_ps(x, b1, acc[2 * r + 1]);
        }
    }
    for (int r = 0; r < kRows; ++r) {
        float* row = out + static_cast<std::ptrdiff_t>(r) * outStride;
        if (columns == kPanel) {
            _mm256_storeu_ps(row, acc[2 * r]);
            _mm256_storeu_ps(row + 8, acc[2 * r + 1]);
        } else {
            alignas(32) std::array<float, kPanel> lanes;
            _mm256_store_ps(lanes.data(), acc[2 * r]);
            _mm256_store_ps(lanes.data() + 8, acc[2 * r + 1]);
            std::copy(lanes.begin(), lanes.begin() + columns, row);
        }
    }
}

// Every panel of B against the rows of A: kRows rows at a time by kernel<kRows>, the
// rest one by one by kernel<1>. Inlined into each target's compute function below.
template <int kRows, typename Kernel>
[[gnu::always_inline]] inline void forEachPanel(const float* a, int rows, int dims,
                                                const float* panels, int n2, float* out) {
    const int panelCount = (n2 + kPanel - 1) / kPanel;
    for (int p = 0; p < panelCount; ++p) {
        const float* panel = panels + static_cast<std::ptrdiff_t>(p) * dims * kPanel;
        const int columns = std::min(kPanel, n2 - p * kPanel);
        float* outColumn = out + static_cast<std::ptrdiff_t>(p) * kPanel;
        int r = 0;
        for (; r + kRows <= rows; r += kRows) {
            Kernel::template run<kRows>(a + static_cast<std::ptrdiff_t>(r) * dims, dims, panel,
                                        outColumn + static_cast<std::ptrdiff_t>(r) * n2, n2,
                                        columns);
        }
        for (; r < rows; ++r) {
            Kernel::template run<1>(a + static_cast<std::ptrdiff_t>(r) * dims, dims, panel,
                                    outColumn + static_cast<std::ptrdiff_t>(r) * n2, n2, columns);
        }
    }
}

struct Avx2Kernel {
    template <int kRows>
    __attribute__((target("avx2,fma"))) static void run(const float* a, int dims,
                                                        const float* panel, float* out,
                                                        int outStride, int columns) {
        panelKernel<kRows>(a, dims, panel, out, outStride, columns);
    }
};

__attribute__((target("avx2,fma"))) void computeAvx2(const float* a, int rows, int dims,
                                                     const float* panels, int n2, float* out) {
    forEachPanel<4, Avx2Kernel>(a, rows, dims, panels, n2, out);
}

// The same panels with AVX-512: a panel's 16 columns are one register, so eight rows
// take eight accumulators and one load of the panel per k (the row values are
// broadcast from memory).
template <int kRows>
__attribute__((target("avx512f"))) inline void panelKernel512(const float* a, int dims,
                                                              const float* panel, float* out,
                                                              int outStride, int columns) {
    __m512 acc[kRows];  // NOLINT(*-avoid-c-arrays): std::array drops the vector alignment
    for (auto& v : acc) {
        v = _mm512_setzero_ps();
    }
    for (int k = 0; k < dims; ++k) {
        const __m512 b = _mm512_load_ps(panel + static_cast<std::ptrdiff_t>(k) * kPanel);
        for (int r = 0; r < kRows; ++r) {
            const __m512 x = _mm512_set1_ps(a[static_cast<std::ptrdiff_t>(r) * dims + k]);
            acc[r] = _mm512_fmadd_ps(x, b, acc[r]);
        }
    }
    const auto mask = static_cast<__mmask16>((1U << columns) - 1U);
    for (int r = 0; r < kRows; ++r) {
        _mm512_mask_storeu_ps(out + static_cast<std::ptrdiff_t>(r) * outStride, mask, acc[r]);
    }
}

struct Avx512Kernel {
    template <int kRows>
    __attribute__((target("avx512f"))) static void run(const float* a, int dims, const float* panel,
                                                       float* out, int outStride, int columns) {
        panelKernel512<kRows>(a, dims, panel, out, outStride, columns);
    }
};

__attribute__((target("avx512f"))) void computeAvx512(const float* a, int rows, int dims,
                                                      const float* panels, int n2, float* out) {
    forEachPanel<8, Avx512Kernel>(a, rows, dims, panels, n2, out);
}
#endif

}  // namespace

FloatDotProducts::FloatDotProducts(const float* b, int n2, int dims) : b_(b), n2_(n2), dims_(dims) {
    if (!cpuHasAvx2Fma() || n2 == 0 || dims == 0) {
        return;
    }
    const int panelCount = (n2 + kPanel - 1) / kPanel;
    // 16 spare floats: the panels start at the first 64-byte boundary (one AVX-512
    // register per panel row).
    panels_.assign(static_cast<std::size_t>(panelCount) * dims * kPanel + 16, 0.0F);
    float* panels = panels_.data() + offset();
    for (int j = 0; j < n2; ++j) {
        const int p = j / kPanel;
        const int t = j % kPanel;
        for (int k = 0; k < dims; ++k) {
            panels[(static_cast<std::size_t>(p) * dims + k) * kPanel + t] =
                b[static_cast<std::size_t>(j) * dims + k];
        }
    }
}

std::size_t FloatDotProducts::offset() const noexcept {
    const auto address = reinterpret_cast<std::uintptr_t>(panels_.data());
    return ((64 - address % 64) % 64) / sizeof(float);
}

void FloatDotProducts::compute(const float* a, int rows, float* out) const {
    if (rows == 0 || n2_ == 0) {
        return;
    }
#if SRS_X86_DISPATCH
    if (!panels_.empty()) {
        if (cpuHasAvx512()) {
            computeAvx512(a, rows, dims_, panels_.data() + offset(), n2_, out);
            return;
        }
        computeAvx2(a, rows, dims_, panels_.data() + offset(), n2_, out);
        return;
    }
#endif
    using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::Map<const RowMatrix> block(a, rows, dims_);
    const Eigen::Map<const RowMatrix> b(b_, n2_, dims_);
    Eigen::Map<RowMatrix> result(out, rows, n2_);
    result.noalias() = block * b.transpose();
}

}  // namespace srs::detail
