// SURF orientation assignment and 64-D descriptor (Bay et al. 2008 sec 3).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "srs/features/surf.hpp"
#include "surf_descriptor_avx2.hpp"

namespace srs {
namespace {

constexpr int kOrientationRadius = 6;   // in units of s
constexpr int kDescriptorSamples = 20;  // 4 sub-regions x 5 samples per axis
constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct OrientationSample {
    int i, j;       // grid offset in units of s
    double weight;  // Gaussian, σ = 2s
};

const std::vector<OrientationSample>& orientationSamples() {
    static const std::vector<OrientationSample> samples = [] {
        std::vector<OrientationSample> s;
        for (int j = -kOrientationRadius; j <= kOrientationRadius; ++j) {
            for (int i = -kOrientationRadius; i <= kOrientationRadius; ++i) {
                if (i * i + j * j <= kOrientationRadius * kOrientationRadius) {
                    s.push_back({i, j, std::exp(-(i * i + j * j) / (2.0 * 2.0 * 2.0))});
                }
            }
        }
        return s;
    }();
    return samples;
}

// Gaussian weights (σ = 3.3s) of the 20 x 20 descriptor samples, which sit at
// (k - 9.5) s along each axis of the keypoint frame.
const std::array<double, kDescriptorSamples * kDescriptorSamples>& descriptorWeights() {
    static const auto weights = [] {
        std::array<double, kDescriptorSamples * kDescriptorSamples> w{};
        for (int j = 0; j < kDescriptorSamples; ++j) {
            for (int i = 0; i < kDescriptorSamples; ++i) {
                const double u = i - 9.5;
                const double v = j - 9.5;
                w[j * kDescriptorSamples + i] = std::exp(-(u * u + v * v) / (2.0 * 3.3 * 3.3));
            }
        }
        return w;
    }();
    return weights;
}

// Rounds half away from zero, like std::lround, without the library call.
int roundToInt(double v) noexcept {
    // Kept as it is, so that the descriptors stay bit for bit what they were; it differs
    // from lround only within an ulp below a half.
    // NOLINTNEXTLINE(bugprone-incorrect-roundings)
    return v >= 0.0 ? static_cast<int>(v + 0.5) : -static_cast<int>(-v + 0.5);
}

// Haar responses (right - left, bottom - top) of lobe size `half` centred on
// (x, y) from 12 table look-ups in integer arithmetic: exact, like the clipped
// haarResponse, since the box sums are integers below 2^32. Inside the image only.
struct IntegerHaar {
    std::int64_t dx, dy;
};
[[gnu::always_inline]] inline IntegerHaar integerHaarInside(const IntegralImage& integral, int x,
                                                            int y, int half) noexcept {
    const std::uint32_t* r0 = integral.row(y - half);
    const std::uint32_t* r1 = integral.row(y);
    const std::uint32_t* r2 = integral.row(y + 1);
    const std::uint32_t* r3 = integral.row(y + half + 1);
    const int c0 = x - half, c1 = x, c2 = x + 1, c3 = x + half + 1;
    const auto right = static_cast<std::int64_t>(r3[c3] - r3[c2] - r0[c3] + r0[c2]);
    const auto left = static_cast<std::int64_t>(r3[c1] - r3[c0] - r0[c1] + r0[c0]);
    const auto bottom = static_cast<std::int64_t>(r3[c3] - r3[c0] - r2[c3] + r2[c0]);
    const auto top = static_cast<std::int64_t>(r1[c3] - r1[c0] - r0[c3] + r0[c0]);
    return {right - left, bottom - top};
}

// Whether the wavelet of lobe size `half` at (x, y) lies inside the image.
bool waveletInside(const IntegralImage& integral, int x, int y, int half) noexcept {
    return x - half >= 0 && y - half >= 0 && x + half + 1 <= integral.width() &&
           y + half + 1 <= integral.height();
}

// The votes' "diamond angle" in [0, 4) (0 along +x, 1 along +y, ...; monotone
// in the true angle) and length, offset + numerator / denominator by quadrant:
//   0: dy / (dx + dy)          1: 1 - dx / (dy - dx)
//   2: 2 - dy / (-dx - dy)     3: 3 + dx / (dx - dy)
// Two votes at a time with SSE2 where available: the same IEEE operations
// (negation, +, -, /, sqrt), so the same bits as the scalar loop.
void pseudoAnglesAndNorms(const double* vx, const double* vy, std::size_t n, double* key,
                          double* norm) noexcept {
    std::size_t k = 0;
#if defined(__SSE2__)
    const __m128d zero = _mm_setzero_pd();
    const __m128d sign = _mm_set1_pd(-0.0);
    const __m128d one = _mm_set1_pd(1.0);
    const __m128d two = _mm_set1_pd(2.0);
    const __m128d three = _mm_set1_pd(3.0);
    const auto select = [](__m128d mask, __m128d a, __m128d b) {
        return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
    };
    for (; k + 2 <= n; k += 2) {
        const __m128d dx = _mm_loadu_pd(vx + k);
        const __m128d dy = _mm_loadu_pd(vy + k);
        const __m128d up = _mm_cmpge_pd(dy, zero);
        const __m128d right = _mm_cmpge_pd(dx, zero);  // else dx < 0 (never NaN)
        const __m128d minusDx = _mm_xor_pd(dx, sign);
        const __m128d minusDy = _mm_xor_pd(dy, sign);
        const __m128d num = select(up, select(right, dy, minusDx), select(right, dx, minusDy));
        const __m128d den = select(up, select(right, _mm_add_pd(dx, dy), _mm_sub_pd(dy, dx)),
                                   select(right, _mm_sub_pd(dx, dy), _mm_sub_pd(minusDx, dy)));
        const __m128d offset = select(up, select(right, zero, one), select(right, three, two));
        _mm_storeu_pd(key + k, _mm_add_pd(offset, _mm_div_pd(num, den)));
        _mm_storeu_pd(norm + k, _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy))));
    }
#endif
    for (; k < n; ++k) {
        const double dx = vx[k];
        const double dy = vy[k];
        const bool up = dy >= 0.0;
        const bool right = dx >= 0.0;
        const double num = up ? (right ? dy : -dx) : (right ? dx : -dy);
        const double den = up ? (right ? dx + dy : dy - dx) : (right ? dx - dy : -dx - dy);
        const double offset = up ? (right ? 0.0 : 1.0) : (right ? 3.0 : 2.0);
        key[k] = offset + num / den;
        norm[k] = std::sqrt(dx * dx + dy * dy);
    }
}

}  // namespace

HaarResponse haarResponse(const IntegralImage& integral, int x, int y, int half) noexcept {
    // Symmetric about the sample pixel: the lobes are the `half` columns (rows)
    // on either side of it, over 2 half + 1 rows (columns); the centre column
    // (row) has weight 0. A 90° rotation of the image maps the wavelets exactly.
    const int side = 2 * half + 1;
    const double right = integral.boxSum(x + 1, y - half, half, side);
    const double left = integral.boxSum(x - half, y - half, half, side);
    const double bottom = integral.boxSum(x - half, y + 1, side, half);
    const double top = integral.boxSum(x - half, y - half, side, half);
    return {right - left, bottom - top};
}

namespace {

// haarResponse at a sample: the exact integer path when the wavelet lies
// inside the image (the same values), the clipped boxes otherwise.
[[gnu::always_inline]] inline HaarResponse haarSample(const IntegralImage& integral, int x, int y,
                                                      int half) noexcept {
    if (waveletInside(integral, x, y, half)) {
        const IntegerHaar h = integerHaarInside(integral, x, y, half);
        return {static_cast<double>(h.dx), static_cast<double>(h.dy)};
    }
    return haarResponse(integral, x, y, half);
}

}  // namespace

float surfOrientation(const IntegralImage& integral, float x, float y, float scale) noexcept {
    const auto& samples = orientationSamples();
    const int half = std::max(1, roundToInt(2.0 * scale));  // wavelet side 4s
    // The samples lie on a grid: column i at round(x + i s), row j at round(y + j s).
    constexpr int kGrid = 2 * kOrientationRadius + 1;
    std::array<int, kGrid> cols{};
    std::array<int, kGrid> rows{};
    for (int k = -kOrientationRadius; k <= kOrientationRadius; ++k) {
        cols[k + kOrientationRadius] = roundToInt(x + k * scale);
        rows[k + kOrientationRadius] = roundToInt(y + k * scale);
    }
    constexpr std::size_t kMaxVotes = kGrid * kGrid;
    // Votes in sample order, structure of arrays; zero votes are left out.
    alignas(32) std::array<double, kMaxVotes> vx;
    alignas(32) std::array<double, kMaxVotes> vy;
    std::size_t n = 0;
    for (const OrientationSample& s : samples) {
        const int px = cols[s.i + kOrientationRadius];
        const int py = rows[s.j + kOrientationRadius];
        const HaarResponse h = haarSample(integral, px, py, half);
        const double dx = s.weight * h.dx;
        const double dy = s.weight * h.dy;
        vx[n] = dx;
        vy[n] = dy;
        n += (dx != 0.0 || dy != 0.0) ? 1 : 0;
    }
    if (n == 0) {
        return 0.0F;
    }
    // Votes are ordered by a pseudo-angle (monotone in the true angle, no
    // trigonometry) and the window of width π/3 is tested geometrically:
    // the angle θ from the window's first vote b to v is below π/3 iff
    // b × v ≥ 0 and b·v > cos(π/3)|b||v|. Same windows as with atan2, a
    // fraction of the cost (atan2 was a quarter of the encoder's time).
    alignas(32) std::array<double, kMaxVotes> key;
    alignas(32) std::array<double, kMaxVotes> norm;
    pseudoAnglesAndNorms(vx.data(), vy.data(), n, key.data(), norm.data());
    struct Vote {
        double key, dx, dy, norm;
    };
    // Ordered by (key, sample order): a bucket pass stable in sample order, then
    // an insertion sort of the whole sequence on the key alone (stable too). It
    // never moves a vote past another bucket's, since the bucket floor(64 key) is
    // monotone in the key, so it only orders each bucket. Equal keys keep their
    // sample order -- the same total order a comparison sort with the sample index
    // as tie-break gives, at a fraction of its cost. The sort moves one-byte vote
    // indices; the votes are copied once, in order.
    constexpr int kBuckets = 256;  // 64 per quadrant of the diamond angle
    std::array<std::uint8_t, kMaxVotes> bucketOf;
    std::array<int, kBuckets> start{};  // first the counts, then the first position
    for (std::size_t k = 0; k < n; ++k) {
        bucketOf[k] =
            static_cast<std::uint8_t>(std::min(kBuckets - 1, static_cast<int>(key[k] * 64.0)));
        ++start[bucketOf[k]];
    }
    int position = 0;  // the running sum in a register, not through memory
    for (int& s : start) {
        const int count = s;
        s = position;
        position += count;
    }
    static_assert(kMaxVotes <= 256, "vote indices are one byte");
    std::array<std::uint8_t, kMaxVotes> order;
    for (std::size_t k = 0; k < n; ++k) {
        order[static_cast<std::size_t>(start[bucketOf[k]]++)] = static_cast<std::uint8_t>(k);
    }
    for (std::size_t p = 1; p < n; ++p) {
        const std::uint8_t v = order[p];
        std::size_t m = p;
        for (; m > 0 && key[order[m - 1]] > key[v]; --m) {
            order[m] = order[m - 1];
        }
        order[m] = v;
    }
    // Sorted votes, then the same votes again (index k >= n is vote k - n
    // turned by 2π) so that the window can run past the end without a test.
    std::array<Vote, 2 * kMaxVotes> votes;
    for (std::size_t p = 0; p < n; ++p) {
        const std::size_t k = order[p];
        votes[p] = {key[k], vx[k], vy[k], norm[k]};
    }
    std::copy(votes.begin(), votes.begin() + static_cast<std::ptrdiff_t>(n),
              votes.begin() + static_cast<std::ptrdiff_t>(n));
    // Sliding window of width π/3: the sums only change when the window
    // passes a vote, so every window starting at a vote covers all cases.
    const double cosWindow = 0.5;  // cos(π/3)
    double bestNorm = -1.0;
    double bestX = 0.0;
    double bestY = 0.0;
    std::size_t end = 0;
    double sumX = 0.0;
    double sumY = 0.0;
    for (std::size_t begin = 0; begin < n; ++begin) {
        const Vote& b = votes[begin];
        const double bNorm = cosWindow * b.norm;
        end = std::max(end, begin);
        while (end < begin + n) {
            const Vote& v = votes[end];
            // a wrapped vote at b's own angle is a full turn away
            if (end >= n && v.key == b.key) {
                break;
            }
            const double cross = b.dx * v.dy - b.dy * v.dx;
            const double dot = b.dx * v.dx + b.dy * v.dy;
            if (!(cross >= 0.0 && dot > bNorm * v.norm)) {
                break;
            }
            sumX += v.dx;
            sumY += v.dy;
            ++end;
        }
        const double windowNorm = sumX * sumX + sumY * sumY;
        if (windowNorm > bestNorm) {
            bestNorm = windowNorm;
            bestX = sumX;
            bestY = sumY;
        }
        if (end > begin) {
            sumX -= b.dx;
            sumY -= b.dy;
        }
    }
    double angle = std::atan2(bestY, bestX);
    if (angle < 0.0) {
        angle += kTwoPi;
    }
    const auto result = static_cast<float>(angle);
    return result >= static_cast<float>(kTwoPi) ? 0.0F : result;
}

namespace {

// The descriptor's sub-region sums, one sample at a time: per sub-region its
// 5 x 5 samples in row order, the same additions in the same order as one
// pass over the 20 x 20 samples in row order.
void scalarDescriptorSums(const IntegralImage& integral, float x, float y, double cosT, double sinT,
                          int half, const std::array<double, kDescriptorSamples>& tCos,
                          const std::array<double, kDescriptorSamples>& tSin,
                          std::array<double, kSurfDescriptorSize>& sums) noexcept {
    const auto& weights = descriptorWeights();
    for (int cellRow = 0; cellRow < 4; ++cellRow) {
        for (int cellCol = 0; cellCol < 4; ++cellCol) {
            double su = 0.0, sv = 0.0, au = 0.0, av = 0.0;
            for (int j = cellRow * 5; j < cellRow * 5 + 5; ++j) {
                for (int i = cellCol * 5; i < cellCol * 5 + 5; ++i) {
                    const int px = roundToInt(x + tCos[i] - tSin[j]);
                    const int py = roundToInt(y + tSin[i] + tCos[j]);
                    const HaarResponse h = haarSample(integral, px, py, half);
                    const double w = weights[j * kDescriptorSamples + i];
                    // Responses expressed along the keypoint's axes.
                    const double ru = w * (h.dx * cosT + h.dy * sinT);
                    const double rv = w * (-h.dx * sinT + h.dy * cosT);
                    su += ru;
                    sv += rv;
                    au += std::abs(ru);
                    av += std::abs(rv);
                }
            }
            const int cell = cellRow * 4 + cellCol;
            sums[cell * 4 + 0] = su;
            sums[cell * 4 + 1] = sv;
            sums[cell * 4 + 2] = au;
            sums[cell * 4 + 3] = av;
        }
    }
}

// The sums scaled to unit length; all zeros if they are all zero.
std::array<float, kSurfDescriptorSize> unitDescriptor(
    const std::array<double, kSurfDescriptorSize>& sums) noexcept {
    double norm = 0.0;
    for (const double s : sums) {
        norm += s * s;
    }
    std::array<float, kSurfDescriptorSize> descriptor{};
    if (norm > 0.0) {
        const double inverse = 1.0 / std::sqrt(norm);
        for (int k = 0; k < kSurfDescriptorSize; ++k) {
            descriptor[k] = static_cast<float>(sums[k] * inverse);
        }
    }
    return descriptor;
}

/// The descriptor's per-axis sample offsets: sample (i, j) sits at
/// (x + u cosθ - v sinθ, y + u sinθ + v cosθ) with u = (i - 9.5) s, v = (j - 9.5) s,
/// the products once per row and column.
struct DescriptorFrame {
    double cosT = 0.0;
    double sinT = 0.0;
    int half = 1;  // wavelet side 2s
    std::array<double, kDescriptorSamples> tCos{};
    std::array<double, kDescriptorSamples> tSin{};
};
DescriptorFrame descriptorFrame(float scale, float orientation) noexcept {
    DescriptorFrame f;
    f.cosT = std::cos(static_cast<double>(orientation));
    f.sinT = std::sin(static_cast<double>(orientation));
    f.half = std::max(1, roundToInt(scale));
    for (int k = 0; k < kDescriptorSamples; ++k) {
        const double t = (k - 9.5) * scale;
        f.tCos[k] = t * f.cosT;
        f.tSin[k] = t * f.sinT;
    }
    return f;
}

}  // namespace

std::array<float, kSurfDescriptorSize> detail::surfDescriptorBaseline(const IntegralImage& integral,
                                                                      float x, float y, float scale,
                                                                      float orientation) noexcept {
    const DescriptorFrame f = descriptorFrame(scale, orientation);
    std::array<double, kSurfDescriptorSize> sums{};
    scalarDescriptorSums(integral, x, y, f.cosT, f.sinT, f.half, f.tCos, f.tSin, sums);
    return unitDescriptor(sums);
}

std::array<float, kSurfDescriptorSize> surfDescriptor(const IntegralImage& integral, float x,
                                                      float y, float scale,
                                                      float orientation) noexcept {
#if SRS_X86_DISPATCH
    const DescriptorFrame f = descriptorFrame(scale, orientation);
    if (detail::cpuHasAvx2() && f.half <= detail::kAvx2MaxHaarHalf) {
        std::array<double, kSurfDescriptorSize> sums{};
        detail::surfDescriptorSumsAvx2(integral, x, y, f.cosT, f.sinT, f.half, f.tCos, f.tSin,
                                       descriptorWeights().data(), sums);
        return unitDescriptor(sums);
    }
#endif
    return detail::surfDescriptorBaseline(integral, x, y, scale, orientation);
}

}  // namespace srs
