// SURF's descriptor sums four samples at a time (surf_descriptor_avx2.hpp).
#include "surf_descriptor_avx2.hpp"

#include "srs/features/surf.hpp"

#if SRS_X86_DISPATCH
#include <immintrin.h>

namespace srs::detail {
namespace {

/// The table's entries at rows + cols of four lanes.
__attribute__((target("avx2"))) inline __m128i gather(const int* table, __m128i rows,
                                                      __m128i cols) noexcept {
    return _mm_i32gather_epi32(table, _mm_add_epi32(rows, cols), 4);
}

/// a - b - c + d lane by lane, modulo 2^32: a box sum from its four corners.
__attribute__((target("avx2"))) inline __m128i box(__m128i a, __m128i b, __m128i c,
                                                   __m128i d) noexcept {
    return _mm_add_epi32(_mm_sub_epi32(_mm_sub_epi32(a, b), c), d);
}

/// Four Haar responses (dx, dy) of lobe `half` at pixels (px, py): the table's exact
/// integer differences when all four wavelets lie inside the image, haarResponse lane by
/// lane otherwise (the same values: the box sums are integers).
struct HaarLanes {
    __m256d dx, dy;
};
__attribute__((target("avx2"))) inline HaarLanes haarLanes(const IntegralImage& integral,
                                                           __m128i px, __m128i py,
                                                           int half) noexcept {
    const __m128i h = _mm_set1_epi32(half);
    const __m128i h1 = _mm_set1_epi32(half + 1);
    const __m128i x0 = _mm_sub_epi32(px, h);
    const __m128i y0 = _mm_sub_epi32(py, h);
    const __m128i x3 = _mm_add_epi32(px, h1);
    const __m128i y3 = _mm_add_epi32(py, h1);
    const __m128i outside =
        _mm_or_si128(_mm_or_si128(_mm_cmplt_epi32(x0, _mm_setzero_si128()),
                                  _mm_cmplt_epi32(y0, _mm_setzero_si128())),
                     _mm_or_si128(_mm_cmpgt_epi32(x3, _mm_set1_epi32(integral.width())),
                                  _mm_cmpgt_epi32(y3, _mm_set1_epi32(integral.height()))));
    if (_mm_movemask_epi8(outside) != 0) {
        alignas(16) std::array<int, 4> xs;
        alignas(16) std::array<int, 4> ys;
        _mm_store_si128(reinterpret_cast<__m128i*>(xs.data()), px);
        _mm_store_si128(reinterpret_cast<__m128i*>(ys.data()), py);
        alignas(32) std::array<double, 4> dx;
        alignas(32) std::array<double, 4> dy;
        for (std::size_t k = 0; k < 4; ++k) {
            const HaarResponse r = haarResponse(integral, xs[k], ys[k], half);
            dx[k] = r.dx;
            dy[k] = r.dy;
        }
        return {_mm256_load_pd(dx.data()), _mm256_load_pd(dy.data())};
    }
    const __m128i stride = _mm_set1_epi32(static_cast<int>(integral.stride()));
    const auto* table = reinterpret_cast<const int*>(integral.row(0));
    const __m128i r0 = _mm_mullo_epi32(y0, stride);
    const __m128i r1 = _mm_mullo_epi32(py, stride);
    const __m128i r2 = _mm_add_epi32(r1, stride);
    const __m128i r3 = _mm_mullo_epi32(y3, stride);
    const __m128i x2 = _mm_add_epi32(px, _mm_set1_epi32(1));
    const __m128i r0x0 = gather(table, r0, x0), r0x1 = gather(table, r0, px);
    const __m128i r0x2 = gather(table, r0, x2), r0x3 = gather(table, r0, x3);
    const __m128i r3x0 = gather(table, r3, x0), r3x1 = gather(table, r3, px);
    const __m128i r3x2 = gather(table, r3, x2), r3x3 = gather(table, r3, x3);
    const __m128i r1x0 = gather(table, r1, x0), r1x3 = gather(table, r1, x3);
    const __m128i r2x0 = gather(table, r2, x0), r2x3 = gather(table, r2, x3);
    // Box sums modulo 2^32, below 2^31 for lobes up to kAvx2MaxHaarHalf: exact.
    const __m128i right = box(r3x3, r3x2, r0x3, r0x2);
    const __m128i left = box(r3x1, r3x0, r0x1, r0x0);
    const __m128i bottom = box(r3x3, r3x0, r2x3, r2x0);
    const __m128i top = box(r1x3, r1x0, r0x3, r0x0);
    return {_mm256_cvtepi32_pd(_mm_sub_epi32(right, left)),
            _mm256_cvtepi32_pd(_mm_sub_epi32(bottom, top))};
}

/// Rounds half away from zero, as the scalar roundToInt: v + ±0.5, truncated.
__attribute__((target("avx2"))) inline __m128i roundLanes(__m256d v) noexcept {
    const __m256d halfWithSign =
        _mm256_or_pd(_mm256_and_pd(v, _mm256_set1_pd(-0.0)), _mm256_set1_pd(0.5));
    return _mm256_cvttpd_epi32(_mm256_add_pd(v, halfWithSign));
}

}  // namespace

__attribute__((target("avx2"))) void surfDescriptorSumsAvx2(
    const IntegralImage& integral, double x, double y, double cosT, double sinT, int half,
    const std::array<double, 20>& tCos, const std::array<double, 20>& tSin, const double* weights,
    std::array<double, 64>& sums) noexcept {
    const __m256d cx = _mm256_set1_pd(x);
    const __m256d cy = _mm256_set1_pd(y);
    const __m256d c = _mm256_set1_pd(cosT);
    const __m256d s = _mm256_set1_pd(sinT);
    const __m256d sign = _mm256_set1_pd(-0.0);
    // Lane l of column k is grid column 5 l + k: sub-region l of the row.
    __m256d colCos[5];  // NOLINT(*-avoid-c-arrays): std::array drops the vector alignment
    __m256d colSin[5];  // NOLINT(*-avoid-c-arrays)
    for (int k = 0; k < 5; ++k) {
        colCos[k] = _mm256_setr_pd(tCos[k], tCos[5 + k], tCos[10 + k], tCos[15 + k]);
        colSin[k] = _mm256_setr_pd(tSin[k], tSin[5 + k], tSin[10 + k], tSin[15 + k]);
    }
    for (int cellRow = 0; cellRow < 4; ++cellRow) {
        __m256d su = _mm256_setzero_pd();
        __m256d sv = _mm256_setzero_pd();
        __m256d au = _mm256_setzero_pd();
        __m256d av = _mm256_setzero_pd();
        for (int j = cellRow * 5; j < cellRow * 5 + 5; ++j) {
            const __m256d rowSin = _mm256_set1_pd(tSin[j]);
            const __m256d rowCos = _mm256_set1_pd(tCos[j]);
            const double* w = weights + j * 20;
            for (int k = 0; k < 5; ++k) {
                const __m128i px = roundLanes(_mm256_sub_pd(_mm256_add_pd(cx, colCos[k]), rowSin));
                const __m128i py = roundLanes(_mm256_add_pd(_mm256_add_pd(cy, colSin[k]), rowCos));
                const HaarLanes r = haarLanes(integral, px, py, half);
                const __m256d wl = _mm256_setr_pd(w[k], w[5 + k], w[10 + k], w[15 + k]);
                // w (dx cosθ + dy sinθ), w (-dx sinθ + dy cosθ), as the scalar loop
                const __m256d ru = _mm256_mul_pd(
                    wl, _mm256_add_pd(_mm256_mul_pd(r.dx, c), _mm256_mul_pd(r.dy, s)));
                const __m256d rv =
                    _mm256_mul_pd(wl, _mm256_add_pd(_mm256_mul_pd(_mm256_xor_pd(r.dx, sign), s),
                                                    _mm256_mul_pd(r.dy, c)));
                su = _mm256_add_pd(su, ru);
                sv = _mm256_add_pd(sv, rv);
                au = _mm256_add_pd(au, _mm256_andnot_pd(sign, ru));
                av = _mm256_add_pd(av, _mm256_andnot_pd(sign, rv));
            }
        }
        alignas(32) std::array<std::array<double, 4>, 4> lanes;  // su, sv, au, av
        _mm256_store_pd(lanes[0].data(), su);
        _mm256_store_pd(lanes[1].data(), sv);
        _mm256_store_pd(lanes[2].data(), au);
        _mm256_store_pd(lanes[3].data(), av);
        for (std::size_t l = 0; l < 4; ++l)
            for (std::size_t q = 0; q < 4; ++q)
                sums[(static_cast<std::size_t>(cellRow) * 4 + l) * 4 + q] = lanes[q][l];
    }
}

}  // namespace srs::detail
#endif
