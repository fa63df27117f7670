#pragma once
// The AVX2 variant of SURF's descriptor sampling loop (surf_descriptor.cpp): four Haar
// samples at a time. Each lane does the scalar loop's operations in the scalar loop's order
// (AVX2 without FMA, like fast_hessian.cpp), so both give the same bits; the tests
// compare them with plain references bit for bit.
#include <array>
#include <cstddef>

#include "cpu_features.hpp"
#include "srs/features/integral_image.hpp"

namespace srs::detail {

/// The largest Haar lobe the AVX2 paths take: its box sums stay below 2^31, so the
/// table's modular differences are exact in 32-bit lanes. Larger lobes take the
/// scalar path.
constexpr int kAvx2MaxHaarHalf = 2000;

#if SRS_X86_DISPATCH
/// The descriptor's 16 sub-region sums (Σu, Σv, Σ|u|, Σ|v| each) of a keypoint at
/// (x, y): sample (i, j) of the 20 × 20 grid at (x + tCos[i] - tSin[j],
/// y + tSin[i] + tCos[j]), rounded half away from zero, Haar lobe `half`, weight
/// weights[20 j + i]. The four sub-regions of a row of them are the four lanes.
void surfDescriptorSumsAvx2(const IntegralImage& integral, double x, double y, double cosT,
                            double sinT, int half, const std::array<double, 20>& tCos,
                            const std::array<double, 20>& tSin, const double* weights,
                            std::array<double, 64>& sums) noexcept;
#endif

}  // namespace srs::detail
