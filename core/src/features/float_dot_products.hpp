#pragma once
// The descriptor matcher's float dot products m_dotp (thesis eq 5.2) of a block
// of rows of A with every row of B. They are only a filter: the matcher bounds
// their rounding error and re-evaluates every candidate exactly, so the order
// of the float operations (and whether they are fused) cannot change a match.
// Eigen's product is compiled for the baseline target (SSE2 on Debian's
// amd64); where the CPU has AVX2 and FMA, a kernel for them is chosen at run
// time instead, about twice as fast, and an AVX-512 one where the CPU has
// that (docs/features.md).
#include <cstddef>
#include <vector>

namespace srs::detail {

class FloatDotProducts {
  public:
    /// `b`: n2 x dims, row-major, kept by pointer (it must outlive this object).
    FloatDotProducts(const float* b, int n2, int dims);

    /// out[r n2 + j] = Σ_k a[r dims + k] b[j dims + k] for r < rows, j < n2;
    /// `a` row-major, rows x dims; `out` row-major, rows x n2.
    void compute(const float* a, int rows, float* out) const;

    /// Whether the AVX2/FMA kernel runs (this machine has them, B is not empty).
    [[nodiscard]] bool usesAvx2() const noexcept { return !panels_.empty(); }

  private:
    [[nodiscard]] std::size_t offset() const noexcept;  // first 64-byte aligned float

    const float* b_;
    int n2_;
    int dims_;
    // B by panels of 16 rows for the AVX2 kernel: panel p, index k holds
    // b[(16 p + t) dims + k] for t < 16 (zero past n2). Empty: Eigen's path.
    std::vector<float> panels_;
};

}  // namespace srs::detail
