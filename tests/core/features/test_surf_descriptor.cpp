// Orientation covariance and rotation invariance of the SURF descriptor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "features/synthetic_images.hpp"
#include "srs/features/surf.hpp"

namespace srs {
namespace {

double angleDifference(double a, double b) {
    double d = std::fmod(a - b, 2 * std::numbers::pi);
    if (d > std::numbers::pi)
        d -= 2 * std::numbers::pi;
    if (d < -std::numbers::pi)
        d += 2 * std::numbers::pi;
    return d;
}

double distance(const std::array<float, 64>& a, const std::array<float, 64>& b) {
    double s = 0;
    for (int k = 0; k < 64; ++k)
        s += (a[k] - b[k]) * (a[k] - b[k]);
    return std::sqrt(s);
}

struct RotationCase {
    double degrees;
    double descriptorTolerance;   // Euclidean distance between unit descriptors
    double orientationTolerance;  // radians, for most detected keypoints
};

class RotatedPatch : public ::testing::TestWithParam<RotationCase> {
  protected:
    void SetUp() override {
        image = test::texturedImage(301, 301, 7, 900);
        m = cv::getRotationMatrix2D(cv::Point2f(150, 150), GetParam().degrees, 1.0);
        cv::warpAffine(image, rotated, m, image.size(), cv::INTER_LINEAR);
    }
    cv::Point2d map(double x, double y) const {
        return {m.at<double>(0, 0) * x + m.at<double>(0, 1) * y + m.at<double>(0, 2),
                m.at<double>(1, 0) * x + m.at<double>(1, 1) * y + m.at<double>(1, 2)};
    }
    // The direction `angle` after the rotation's linear part.
    double mapAngle(double angle) const {
        const double ex =
            m.at<double>(0, 0) * std::cos(angle) + m.at<double>(0, 1) * std::sin(angle);
        const double ey =
            m.at<double>(1, 0) * std::cos(angle) + m.at<double>(1, 1) * std::sin(angle);
        return std::atan2(ey, ex);
    }
    cv::Mat image, rotated, m;
};

// The descriptor of a rotated patch, taken at the rotated orientation, equals
// the unrotated one up to resampling (bilinear warp, pixel-rounded samples).
TEST_P(RotatedPatch, DescriptorIsInvariant) {
    const IntegralImage a(image);
    const IntegralImage b(rotated);
    double worst = 0;
    for (const cv::Point2f p : {cv::Point2f(150, 150), cv::Point2f(130, 160), cv::Point2f(165, 140),
                                cv::Point2f(150, 125), cv::Point2f(140, 140)}) {
        for (const float scale : {2.0F, 3.2F}) {
            for (const float o1 : {0.0F, 0.7F, 2.5F}) {
                const cv::Point2d q = map(p.x, p.y);
                const auto d1 = surfDescriptor(a, p.x, p.y, scale, o1);
                const auto d2 = surfDescriptor(b, static_cast<float>(q.x), static_cast<float>(q.y),
                                               scale, static_cast<float>(mapAngle(o1)));
                worst = std::max(worst, distance(d1, d2));
            }
        }
    }
    EXPECT_LT(worst, GetParam().descriptorTolerance);
    RecordProperty("worst_distance", std::to_string(worst));
}

// The orientation of detected keypoints turns with the image: for keypoints
// re-detected at the mapped position and scale, most orientations agree with
// the mapped orientation (keypoints with two near-equal dominant directions
// may flip, which is why the paper's orientation is not exact).
TEST_P(RotatedPatch, OrientationIsCovariant) {
    FeatureParameters p;
    p.surfHessianThreshold = 100;
    const SurfResult ka = detectAndDescribe(image, p);
    const SurfResult kb = detectAndDescribe(rotated, p);
    int paired = 0;
    int agreeing = 0;
    std::vector<double> errors;
    for (const SurfKeypoint& k : ka.keypoints) {
        const cv::Point2d q = map(k.x, k.y);
        if (std::hypot(q.x - 150, q.y - 150) > 150 - 12 * k.scale)
            continue;  // keep inside
        for (const SurfKeypoint& l : kb.keypoints) {
            if (std::hypot(l.x - q.x, l.y - q.y) < 1.0 && std::abs(l.scale / k.scale - 1) < 0.1) {
                ++paired;
                const double e = std::abs(angleDifference(l.orientation, mapAngle(k.orientation)));
                errors.push_back(e);
                agreeing += e < GetParam().orientationTolerance;
                break;
            }
        }
    }
    ASSERT_GT(paired, 30);
    // The re-detected keypoint itself moves by up to a pixel and 10% in scale,
    // so its Haar samples differ: 0.2 rad (11°) is well inside what the
    // descriptor tolerates (its sub-regions are 5s wide).
    EXPECT_GE(agreeing, 0.75 * paired) << agreeing << "/" << paired;
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    EXPECT_LT(errors[errors.size() / 2], 0.1) << "median orientation error";
    RecordProperty("median_error", std::to_string(errors[errors.size() / 2]));
}

INSTANTIATE_TEST_SUITE_P(Angles, RotatedPatch,
                         ::testing::Values(RotationCase{90.0, 0.05, 0.05},
                                           RotationCase{30.0, 0.30, 0.20},
                                           RotationCase{-45.0, 0.30, 0.20}));

TEST(SurfDescriptor, UnrelatedPatchesAreFarApart) {
    const cv::Mat image = test::texturedImage(301, 301, 7, 900);
    const IntegralImage a(image);
    const auto d1 = surfDescriptor(a, 100, 100, 3.0F, 0.0F);
    const auto d2 = surfDescriptor(a, 200, 180, 3.0F, 0.0F);
    EXPECT_GT(distance(d1, d2), 0.5);
}

TEST(SurfDescriptor, FlatRegionGivesZerosAndLinearRampGivesKnownLayout) {
    const IntegralImage flat(cv::Mat(100, 100, CV_8U, cv::Scalar(77)));
    const auto zero = surfDescriptor(flat, 50, 50, 2.0F, 0.0F);
    for (const float v : zero)
        EXPECT_EQ(v, 0.0F);
    // A horizontal ramp: dy = 0 everywhere and dx > 0, so in each sub-region
    // Σdx = Σ|dx| and Σdy = Σ|dy| = 0; the 16 sub-regions weigh as the Gaussian does.
    cv::Mat ramp(200, 200, CV_8U);
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x)
            ramp.at<unsigned char>(y, x) = static_cast<unsigned char>(x);
    const IntegralImage r(ramp);
    const auto d = surfDescriptor(r, 100, 100, 2.0F, 0.0F);
    for (int cell = 0; cell < 16; ++cell) {
        EXPECT_GT(d[cell * 4 + 0], 0.0F);
        EXPECT_FLOAT_EQ(d[cell * 4 + 0], d[cell * 4 + 2]);
        EXPECT_EQ(d[cell * 4 + 1], 0.0F);
        EXPECT_EQ(d[cell * 4 + 3], 0.0F);
    }
    // Central sub-regions (1,1) outweigh corner ones (0,0) under σ = 3.3s.
    EXPECT_GT(d[(1 * 4 + 1) * 4], d[0]);
    // Upright ramp: the gradient points along +x, so the orientation is ~0.
    const float o = surfOrientation(r, 100, 100, 2.0F);
    EXPECT_LT(std::abs(angleDifference(o, 0.0)), 0.05);
}

/// 320 x 240 uniform noise blurred by σ, stretched to 0-255 (draws from `rng`).
cv::Mat smoothNoise(cv::RNG& rng, double sigma) {
    cv::Mat noise(240, 320, CV_32F);
    rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), sigma);
    cv::Mat grey;
    cv::normalize(noise, grey, 0, 255, cv::NORM_MINMAX, CV_8U);
    return grey;
}

// The descriptor as the paper defines it, written out plainly: the 20 x 20
// samples in row order, each a clipped Haar response at the rotated,
// rounded position, Gaussian weighted, turned into the keypoint's frame and
// summed into its sub-region. The implementation precomputes the positions,
// takes an unclipped integer path when the whole window is inside and sums
// sub-region by sub-region; none of that may change a single bit.
std::array<float, 64> referenceDescriptor(const IntegralImage& integral, float x, float y,
                                          float scale, float orientation) {
    const auto round = [](double v) {
        return v >= 0.0 ? static_cast<int>(v + 0.5) : -static_cast<int>(-v + 0.5);
    };
    const double c = std::cos(static_cast<double>(orientation));
    const double s = std::sin(static_cast<double>(orientation));
    const int half = std::max(1, round(scale));
    std::array<double, 64> sums{};
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 20; ++i) {
            const double u = (i - 9.5) * scale;
            const double v = (j - 9.5) * scale;
            const auto h =
                haarResponse(integral, round(x + u * c - v * s), round(y + u * s + v * c), half);
            const double w =
                std::exp(-((i - 9.5) * (i - 9.5) + (j - 9.5) * (j - 9.5)) / (2.0 * 3.3 * 3.3));
            const double ru = w * (h.dx * c + h.dy * s);
            const double rv = w * (-h.dx * s + h.dy * c);
            const int cell = (j / 5) * 4 + i / 5;
            sums[cell * 4 + 0] += ru;
            sums[cell * 4 + 1] += rv;
            sums[cell * 4 + 2] += std::abs(ru);
            sums[cell * 4 + 3] += std::abs(rv);
        }
    double norm = 0;
    for (const double v : sums)
        norm += v * v;
    std::array<float, 64> d{};
    if (norm > 0)
        for (int k = 0; k < 64; ++k)
            d[k] = static_cast<float>(sums[k] * (1.0 / std::sqrt(norm)));
    return d;
}

TEST(SurfDescriptor, EqualsThePlainDefinitionBitForBit) {
    cv::RNG rng(23);
    const IntegralImage integral(smoothNoise(rng, 1.5));
    int clipped = 0;
    for (int k = 0; k < 2000; ++k) {
        // Anywhere in the frame, so that many windows cross the border.
        const auto x = static_cast<float>(rng.uniform(0.0, 320.0));
        const auto y = static_cast<float>(rng.uniform(0.0, 240.0));
        const auto scale = static_cast<float>(rng.uniform(1.2, 8.0));
        const auto orientation = static_cast<float>(rng.uniform(0.0, 2 * std::numbers::pi));
        // surfDescriptor takes the AVX2 path where the CPU has it; the baseline is the
        // one-sample-at-a-time loop. Both must be the definition, bit for bit.
        const auto ours = surfDescriptor(integral, x, y, scale, orientation);
        const auto baseline = detail::surfDescriptorBaseline(integral, x, y, scale, orientation);
        const auto reference = referenceDescriptor(integral, x, y, scale, orientation);
        ASSERT_EQ(std::memcmp(ours.data(), reference.data(), sizeof(float) * 64), 0)
            << "keypoint " << k << " at (" << x << ", " << y << "), s " << scale;
        ASSERT_EQ(std::memcmp(baseline.data(), reference.data(), sizeof(float) * 64), 0)
            << "baseline, keypoint " << k << " at (" << x << ", " << y << "), s " << scale;
        const double reach = 9.5 * std::sqrt(2.0) * scale + scale + 2;
        clipped += x < reach || y < reach || x > 320 - reach || y > 240 - reach;
    }
    EXPECT_GT(clipped, 500);  // both paths exercised
}

// The orientation's sliding window, done the paper's way as a brute-force
// reference: every vote's angle by atan2 in double precision, sorted, and for
// every window starting at a vote the sum of the votes within π/3. The
// implementation orders by a pseudo-angle and tests the window geometrically
// (docs/features.md); both must pick the same window.
double referenceOrientation(const IntegralImage& integral, float x, float y, float scale) {
    const auto round = [](double v) {
        return v >= 0.0 ? static_cast<int>(v + 0.5) : -static_cast<int>(-v + 0.5);
    };
    const int half = std::max(1, round(2.0 * scale));
    struct Vote {
        double angle, dx, dy;
    };
    std::vector<Vote> votes;
    for (int j = -6; j <= 6; ++j)
        for (int i = -6; i <= 6; ++i) {
            if (i * i + j * j > 36)
                continue;
            const double w = std::exp(-(i * i + j * j) / 8.0);  // σ = 2s
            const auto h = haarResponse(integral, round(x + i * scale), round(y + j * scale), half);
            if (h.dx == 0.0 && h.dy == 0.0)
                continue;
            votes.push_back({std::atan2(w * h.dy, w * h.dx), w * h.dx, w * h.dy});
        }
    if (votes.empty())
        return 0.0;
    double best = -1, bx = 0, by = 0;
    for (const auto& b : votes) {  // O(n²): every window that starts at a vote
        double sx = 0, sy = 0;
        for (const auto& v : votes) {
            double d = v.angle - b.angle;
            if (d < 0)
                d += 2 * std::numbers::pi;
            if (d < std::numbers::pi / 3) {
                sx += v.dx;
                sy += v.dy;
            }
        }
        if (sx * sx + sy * sy > best) {
            best = sx * sx + sy * sy;
            bx = sx;
            by = sy;
        }
    }
    const double a = std::atan2(by, bx);
    return a < 0 ? a + 2 * std::numbers::pi : a;
}

TEST(SurfOrientation, PicksTheSameWindowAsTheAtan2Reference) {
    cv::RNG rng(11);
    const IntegralImage integral(smoothNoise(rng, 2.0));
    int agree = 0, total = 0;
    for (int k = 0; k < 3000; ++k) {
        const auto x = static_cast<float>(rng.uniform(0.0, 320.0));
        const auto y = static_cast<float>(rng.uniform(0.0, 240.0));
        const auto scale = static_cast<float>(rng.uniform(1.2, 6.0));
        const double ours = surfOrientation(integral, x, y, scale);
        const double reference = referenceOrientation(integral, x, y, scale);
        ++total;
        agree += std::abs(angleDifference(ours, reference)) < 1e-4 ? 1 : 0;
    }
    // Differences can only come from a vote exactly on a window edge, where
    // the two tests round differently: none expected in 3000 keypoints.
    RecordProperty("agree", agree);
    EXPECT_GE(agree, total - 3) << agree << " of " << total;
}

}  // namespace
}  // namespace srs
