// SURF orientation assignment and 64-D descriptor (Bay et al. 2008 sec 3).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "srs/features/surf.hpp"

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
int roundToInt(double v) {
    return v >= 0.0 ? static_cast<int>(v + 0.5) : -static_cast<int>(-v + 0.5);
}

// haarResponse without clipping, for samples whose wavelet lies inside the image.
HaarResponse haarInside(const IntegralImage& integral, int x, int y, int half) noexcept {
    const auto box = [&](int x0, int y0, int x1, int y1) {
        return static_cast<double>(integral.boxSumUnchecked(x0, y0, x1, y1));
    };
    const double right = box(x + 1, y - half, x + half + 1, y + half + 1);
    const double left = box(x - half, y - half, x, y + half + 1);
    const double bottom = box(x - half, y + 1, x + half + 1, y + half + 1);
    const double top = box(x - half, y - half, x + half + 1, y);
    return {right - left, bottom - top};
}

// haarResponse, taking the unclipped path when the wavelet lies inside the image.
HaarResponse haarAt(const IntegralImage& integral, int x, int y, int half) noexcept {
    if (x - half >= 0 && y - half >= 0 && x + half + 1 <= integral.width() &&
        y + half + 1 <= integral.height()) {
        return haarInside(integral, x, y, half);
    }
    return haarResponse(integral, x, y, half);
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

float surfOrientation(const IntegralImage& integral, float x, float y, float scale) noexcept {
    const auto& samples = orientationSamples();
    const int half = std::max(1, roundToInt(2.0 * scale));  // wavelet side 4s
    // Votes are ordered by a pseudo-angle (monotone in the true angle, no
    // trigonometry) and the window of width π/3 is tested geometrically:
    // the angle θ from the window's first vote b to v is below π/3 iff
    // b × v ≥ 0 and b·v > cos(π/3)|b||v|. Same windows as with atan2, a
    // fraction of the cost (atan2 was a quarter of the encoder's time).
    struct Vote {
        double key, dx, dy, norm;
    };
    constexpr std::size_t kMaxVotes = 4 * (kOrientationRadius + 1) * (kOrientationRadius + 1);
    std::array<Vote, kMaxVotes> unsorted;  // [0, n) used, in sample order
    std::size_t n = 0;
    for (const OrientationSample& s : samples) {
        const HaarResponse h =
            haarAt(integral, roundToInt(x + s.i * scale), roundToInt(y + s.j * scale), half);
        const double dx = s.weight * h.dx;
        const double dy = s.weight * h.dy;
        if (dx == 0.0 && dy == 0.0) {
            continue;
        }
        // the "diamond angle" in [0, 4): 0 along +x, 1 along +y, ...
        const double key = dy >= 0.0 ? (dx >= 0.0 ? dy / (dx + dy) : 1.0 - dx / (dy - dx))
                                     : (dx < 0.0 ? 2.0 - dy / (-dx - dy) : 3.0 + dx / (dx - dy));
        unsorted[n++] = {key, dx, dy, std::sqrt(dx * dx + dy * dy)};
    }
    if (n == 0) {
        return 0.0F;
    }
    // Ordered by (key, sample order): a bucket pass stable in sample order,
    // then an insertion sort inside each bucket (stable too), so equal keys
    // keep their sample order -- the same total order a comparison sort with
    // the sample index as tie-break gives, at a fraction of its cost.
    constexpr int kBuckets = 64;  // 16 per quadrant of the diamond angle
    std::array<std::uint8_t, kMaxVotes> bucketOf;
    std::array<int, kBuckets + 1> start{};
    for (std::size_t k = 0; k < n; ++k) {
        bucketOf[k] = static_cast<std::uint8_t>(
            std::min(kBuckets - 1, static_cast<int>(unsorted[k].key * 16.0)));
        ++start[bucketOf[k] + 1];
    }
    for (int b = 0; b < kBuckets; ++b) {
        start[b + 1] += start[b];
    }
    std::array<Vote, kMaxVotes> votes;
    std::array<int, kBuckets> fill{};
    for (std::size_t k = 0; k < n; ++k) {
        const int b = bucketOf[k];
        votes[static_cast<std::size_t>(start[b] + fill[b]++)] = unsorted[k];
    }
    for (int b = 0; b < kBuckets; ++b) {
        for (int k = start[b] + 1; k < start[b + 1]; ++k) {
            const Vote v = votes[static_cast<std::size_t>(k)];
            int m = k;
            for (; m > start[b] && votes[static_cast<std::size_t>(m - 1)].key > v.key; --m) {
                votes[static_cast<std::size_t>(m)] = votes[static_cast<std::size_t>(m - 1)];
            }
            votes[static_cast<std::size_t>(m)] = v;
        }
    }
    // Sliding window of width π/3: the sums only change when the window
    // passes a vote, so every window starting at a vote covers all cases.
    const double cosWindow = 0.5;  // cos(π/3)
    double bestNorm = -1.0;
    double bestX = 0.0;
    double bestY = 0.0;
    // Votes in the doubled sequence: index k >= n is vote k - n turned by 2π.
    std::size_t end = 0;
    double sumX = 0.0;
    double sumY = 0.0;
    for (std::size_t begin = 0; begin < n; ++begin) {
        const Vote& b = votes[begin];
        end = std::max(end, begin);
        while (end < begin + n) {
            const bool wrapped = end >= n;
            const Vote& v = votes[wrapped ? end - n : end];
            // a wrapped vote at b's own angle is a full turn away
            if (wrapped && v.key == b.key) {
                break;
            }
            const double cross = b.dx * v.dy - b.dy * v.dx;
            const double dot = b.dx * v.dx + b.dy * v.dy;
            if (!(cross >= 0.0 && dot > cosWindow * b.norm * v.norm)) {
                break;
            }
            sumX += v.dx;
            sumY += v.dy;
            ++end;
        }
        const double norm = sumX * sumX + sumY * sumY;
        if (norm > bestNorm) {
            bestNorm = norm;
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

std::array<float, kSurfDescriptorSize> surfDescriptor(const IntegralImage& integral, float x,
                                                      float y, float scale,
                                                      float orientation) noexcept {
    const auto& weights = descriptorWeights();
    const double cosT = std::cos(static_cast<double>(orientation));
    const double sinT = std::sin(static_cast<double>(orientation));
    const int half = std::max(1, roundToInt(scale));  // wavelet side 2s
    std::array<double, kSurfDescriptorSize> sums{};
    for (int j = 0; j < kDescriptorSamples; ++j) {
        const double v = (j - 9.5) * scale;
        for (int i = 0; i < kDescriptorSamples; ++i) {
            const double u = (i - 9.5) * scale;
            // Sample position in the image: keypoint frame rotated by the orientation.
            const double px = x + u * cosT - v * sinT;
            const double py = y + u * sinT + v * cosT;
            const int ix = roundToInt(px);
            const int iy = roundToInt(py);
            const HaarResponse h = haarAt(integral, ix, iy, half);
            const double w = weights[j * kDescriptorSamples + i];
            // Responses expressed along the keypoint's axes.
            const double ru = w * (h.dx * cosT + h.dy * sinT);
            const double rv = w * (-h.dx * sinT + h.dy * cosT);
            const int cell = (j / 5) * 4 + (i / 5);
            sums[cell * 4 + 0] += ru;
            sums[cell * 4 + 1] += rv;
            sums[cell * 4 + 2] += std::abs(ru);
            sums[cell * 4 + 3] += std::abs(rv);
        }
    }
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

}  // namespace srs
