// The precise-depth additions: ZNCC refinement of x2 along the epipolar line
// against a frame shifted by a known sub-pixel amount, and the local
// flow-consistency check on hand-made flow fields (one surface with an
// outlier, two surfaces meeting, a slanted surface).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <random>

#include "srs/depth/flow_consistency.hpp"
#include "srs/depth/flow_refinement.hpp"

namespace {

/// A random texture blurred a little (so bilinear shifts are well defined).
cv::Mat texture(cv::Size size, unsigned seed) {
    cv::Mat noise(size, CV_32F);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::UNIFORM, 0.0, 255.0);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
    return noise;
}

/// f2(x, y) = f1(x + shift, y): a point at x1 in f1 is at x1 - shift in f2 (flow u = shift).
cv::Mat shifted(const cv::Mat& f1, double shift) {
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, -shift, 0, 1, 0);
    cv::Mat f2;
    cv::warpAffine(f1, f2, m, f1.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
    return f2;
}

}  // namespace

TEST(FlowRefinement, FindsTheSubPixelShiftAlongTheLine) {
    const cv::Mat f1 = texture({200, 120}, 7);
    const double shift = 2.3;
    const cv::Mat f2 = shifted(f1, shift);
    std::vector<srs::FlowCorrespondence> flows;
    for (float x = 30; x < 170; x += 20)
        for (float y = 30; y < 100; y += 20)
            flows.push_back({x, y, x - 2.0f, y, 0});  // SURF-like: 0.3 px off
    const auto refined = srs::refineFlows(f1, f2, flows, {5, 3, 0.9});
    for (std::size_t i = 0; i < flows.size(); ++i) {
        EXPECT_TRUE(refined.accepted[i]);
        EXPECT_GT(refined.correlation[i], 0.95f);
        EXPECT_NEAR(refined.flows[i].x1 - refined.flows[i].x2, shift, 0.1) << i;  // u refined
        EXPECT_EQ(refined.flows[i].y2, flows[i].y2);
    }
}

// The 2-D alignment after the ZNCC peak: on an oblique texture a y2 that is off, as SURF's
// localisation leaves it, pulls the ZNCC's best x along the stripes; aligning x and y together
// recovers the true flow, which the parabola alone cannot.
TEST(FlowRefinement, TwoDimensionalAlignmentRemovesTheApertureError) {
    // Noise smeared along a line at 30° from the x axis: texture elongated obliquely.
    cv::Mat f1 = texture({240, 160}, 11);
    cv::Mat line = cv::Mat::zeros(15, 15, CV_32F);
    cv::line(line, {7 - 6, 7 + 3}, {7 + 6, 7 - 3}, cv::Scalar(1.0), 1, cv::LINE_AA);
    line /= cv::sum(line)[0];
    cv::filter2D(f1, f1, -1, line);
    double parabolaError = 0, alignedError = 0, alignedY = 0;
    int n = 0;
    for (const double shift : {2.1, 2.35, 2.5, 2.8}) {
        const cv::Mat f2 = shifted(f1, shift);
        std::vector<srs::FlowCorrespondence> flows;
        for (float x = 30; x < 210; x += 15)
            for (float y = 30; y < 130; y += 15)
                flows.push_back({x, y, x - 2.0f, y + 0.2f, 0});  // y2 0.2 px off
        srs::FlowRefinementParameters p{5, 3, 0.5};
        const auto parabola = srs::refineFlows(f1, f2, flows, p);
        p.iterations = 5;
        const auto aligned = srs::refineFlows(f1, f2, flows, p);
        for (std::size_t i = 0; i < flows.size(); ++i) {
            parabolaError += std::abs(parabola.flows[i].x1 - parabola.flows[i].x2 - shift);
            alignedError += std::abs(aligned.flows[i].x1 - aligned.flows[i].x2 - shift);
            alignedY += std::abs(aligned.flows[i].y2 - flows[i].y1);  // truth: y2 = y1
            ++n;
        }
    }
    parabolaError /= n;
    alignedError /= n;
    alignedY /= n;
    RecordProperty("parabola_mean_error", std::to_string(parabolaError));
    RecordProperty("aligned_mean_error", std::to_string(alignedError));
    std::printf("mean |u error|: parabola %.4f px, aligned %.4f px; aligned |y2 error| %.4f px\n",
                parabolaError, alignedError, alignedY);
    EXPECT_GT(parabolaError, 0.1);  // the aperture error is there
    EXPECT_LT(alignedError, 0.05);
    EXPECT_LT(alignedY, 0.05);
}

// Baby2's case (docs/depth.md "The row of f2"): near a nearly horizontal edge a y2 that is
// off by its SURF localisation moves the best x along the edge by (y error) / slope, far more
// than the aperture error of texture, and the 2-D alignment can slide along the edge instead
// of removing it. Given the right row (as refine_row_neighbours takes it from the
// neighbouring flows) and aligned in x only, the shift comes out exact.
TEST(FlowRefinement, OnTheRightRowANearlyHorizontalEdgeGivesTheRightShift) {
    // A bright half-plane below the line y = 60 + 0.2 x (slope 1:5), blurred, with faint
    // texture: the patch is dominated by the edge.
    cv::Mat f1(120, 240, CV_32F);
    for (int y = 0; y < f1.rows; ++y)
        for (int x = 0; x < f1.cols; ++x)
            f1.at<float>(y, x) = y > 60 + 0.2 * x ? 200.f : 60.f;
    cv::GaussianBlur(f1, f1, cv::Size(0, 0), 1.2);
    f1 += 0.05 * texture(f1.size(), 21);
    const double shift = 2.4;
    const cv::Mat f2 = shifted(f1, shift);
    std::vector<srs::FlowCorrespondence> offRow, onRow;
    for (float x = 60; x < 200; x += 10) {
        const float y = 60.f + 0.2f * x;                  // on the edge
        offRow.push_back({x, y, x - 2.0f, y + 0.6f, 0});  // SURF's y2 0.6 px off
        onRow.push_back({x, y, x - 2.0f, y, 0});          // the row from elsewhere
    }
    srs::FlowRefinementParameters p{5, 3, 0.5};
    p.iterations = 5;
    const auto twoD = srs::refineFlows(f1, f2, offRow, p);
    p.fixedRow = true;
    const auto fixedOffRow = srs::refineFlows(f1, f2, offRow, p);
    const auto fixedOnRow = srs::refineFlows(f1, f2, onRow, p);
    double errorTwoD = 0, errorFixedOffRow = 0, errorFixedOnRow = 0;
    for (std::size_t i = 0; i < onRow.size(); ++i) {
        errorTwoD += std::abs(twoD.flows[i].x1 - twoD.flows[i].x2 - shift);
        errorFixedOffRow += std::abs(fixedOffRow.flows[i].x1 - fixedOffRow.flows[i].x2 - shift);
        errorFixedOnRow += std::abs(fixedOnRow.flows[i].x1 - fixedOnRow.flows[i].x2 - shift);
        EXPECT_EQ(fixedOnRow.flows[i].y2, onRow[i].y2);  // the row is kept
        EXPECT_TRUE(fixedOnRow.accepted[i]);
    }
    const auto n = static_cast<double>(onRow.size());
    std::printf(
        "mean |u error| with y2 0.6 px off: 2-D %.3f px, x only %.3f px; on the row, x "
        "only: %.4f px\n",
        errorTwoD / n, errorFixedOffRow / n, errorFixedOnRow / n);
    EXPECT_GT(errorFixedOffRow / n, 1.0);  // 0.6 px / 0.2: the row error becomes 3 px of x
    EXPECT_GT(errorTwoD / n, 1.0);         // and the 2-D alignment does not undo it
    EXPECT_LT(errorFixedOnRow / n, 0.05);
}

TEST(FlowRefinement, RejectsMismatchesAndLeavesWhatItCannotCheck) {
    const cv::Mat f1 = texture({200, 120}, 8);
    const cv::Mat f2 = shifted(f1, 4.0);
    std::vector<srs::FlowCorrespondence> flows{
        {100, 60, 96, 60, 0},   // right
        {100, 60, 121, 60, 1},  // a mismatch 25 px away along the line: no peak there
        {2, 60, -2, 60, 2},     // the patch leaves the frame: kept as it is
    };
    const auto refined = srs::refineFlows(f1, f2, flows, {5, 3, 0.9});
    EXPECT_TRUE(refined.accepted[0]);
    EXPECT_NEAR(refined.flows[0].x2, 96.0f, 0.1f);
    EXPECT_FALSE(refined.accepted[1]);
    EXPECT_TRUE(refined.accepted[2]);
    EXPECT_TRUE(std::isnan(refined.correlation[2]));
    EXPECT_EQ(refined.flows[2].x2, -2.0f);
    // radius 0: off, nothing changes
    const auto off = srs::refineFlows(f1, f2, flows, {0, 3, 0.9});
    EXPECT_EQ(off.flows[1].x2, 121.0f);
    EXPECT_TRUE(off.accepted[1]);
}

namespace {
std::vector<srs::FlowCorrespondence> grid(float x0, float x1, float u, float step = 10) {
    std::vector<srs::FlowCorrespondence> out;
    for (float x = x0; x < x1; x += step)
        for (float y = 0; y < 100; y += step)
            out.push_back({x, y, x - u, y, 0});
    return out;
}
}  // namespace

TEST(FlowConsistency, AnOutlierHasNoSupportNeighboursOnTheSameSurfaceDo) {
    auto support = grid(0, 100, 5.0f);
    const std::vector<srs::FlowCorrespondence> flows{
        {45, 45, 40, 45, 0},     // u = 5: agrees with all 8 neighbours
        {45, 45, 33, 45, 1},     // u = 12: a gross mismatch
        {55, 55, 49.6f, 55, 2},  // u = 5.4: within 0.5 px
    };
    const auto keep = srs::consistentFlows(flows, support, {8, 3, 0.5});
    EXPECT_EQ(keep, (std::vector<unsigned char>{1, 0, 1}));
    // with fewer support flows than minSupport there is nothing to check against
    const auto few = srs::consistentFlows(flows, std::span(support).first(2), {8, 3, 0.5});
    EXPECT_EQ(few, (std::vector<unsigned char>{1, 1, 1}));
    // off
    EXPECT_EQ(srs::consistentFlows(flows, support, {0, 3, 0.5}),
              (std::vector<unsigned char>{1, 1, 1}));
}

TEST(FlowConsistency, FlowsAtADepthDiscontinuityKeepTheirSurface) {
    // left surface u = 5 (x < 50), right surface u = 10 (x >= 50)
    auto support = grid(0, 50, 5.0f);
    const auto right = grid(50, 100, 10.0f);
    support.insert(support.end(), right.begin(), right.end());
    const std::vector<srs::FlowCorrespondence> flows{
        {49, 50, 44, 50, 0}, {53, 50, 43, 50, 1}, {53, 50, 48, 50, 2}};
    // at the edge, 8 neighbours mix both surfaces (the one at (50, 50) is within
    // the 1.5 px exclusion of (49, 50)): each true flow has ≥ 3 of its own
    const auto keep = srs::consistentFlows(flows, support, {8, 3, 0.5});
    EXPECT_EQ(keep[0], 1);
    EXPECT_EQ(keep[1], 1);
    // (53, 50) with the left surface's flow: of its 8 nearest only (40, 50) and
    // one of (40, 40) / (40, 60) are on the left, so it goes
    EXPECT_EQ(keep[2], 0);
}

TEST(FlowConsistency, TheSameKeypointDoesNotVouchForItself) {
    // a mismatch that pass (a) made identically: its twin sits at distance 0
    auto support = grid(0, 100, 5.0f);
    support.push_back({45, 45, 33, 45, 9});        // u = 12, same position as the flow below
    support.push_back({45.5f, 45, 33.5f, 45, 9});  // and in another channel, 0.5 px away
    const std::vector<srs::FlowCorrespondence> flows{{45, 45, 33, 45, 0}};
    EXPECT_EQ(srs::consistentFlows(flows, support, {8, 2, 0.5}), (std::vector<unsigned char>{0}));
}

TEST(FlowConsistency, TheGradientAllowanceKeepsASlantedSurface) {
    // u = 5 + 0.1 x: neighbours 10 px away differ by 1 px
    std::vector<srs::FlowCorrespondence> support;
    for (float x = 0; x < 100; x += 10)
        for (float y = 0; y < 100; y += 10)
            support.push_back({x, y, x - (5 + 0.1f * x), y, 0});
    const std::vector<srs::FlowCorrespondence> flows{{45, 45, 45 - 9.5f, 45, 0}};
    srs::FlowConsistencyParameters p{8, 3, 0.3};
    EXPECT_EQ(srs::consistentFlows(flows, support, p)[0], 0);  // neighbours differ by ≥ 0.5 px
    p.gradient = 0.12;  // 0.3 + 0.12·(≥ 7.07 px) ≥ 1.15 px
    EXPECT_EQ(srs::consistentFlows(flows, support, p)[0], 1);
}

TEST(FlowConsistency, NeighbourhoodFlowIsTheMedianOfTheNearest) {
    std::vector<srs::FlowCorrespondence> support{
        {10, 10, 5, 10, 0}, {12, 10, 6, 10, 0}, {10, 12, 3, 12, 0}, {90, 90, 0, 90, 0}};
    // the 3 nearest of (11, 14): u = 5, 6, 7 → 6; the far one (u = 90) is not among them
    EXPECT_FLOAT_EQ(srs::neighbourhoodFlow(11, 14, support, {3, 1, 0.5}), 6.0f);
    // within the 1.5 px exclusion of (11, 11) are all three near ones: only u = 90 is left
    EXPECT_FLOAT_EQ(srs::neighbourhoodFlow(11, 11, support, {3, 1, 0.5}), 90.0f);
    EXPECT_TRUE(std::isnan(srs::neighbourhoodFlow(11, 11, {}, {3, 1, 0.5})));
}

TEST(FlowConsistency, NeighbourhoodVerticalFlowIsTheMedianOfTheNearest) {
    std::vector<srs::FlowCorrespondence> support{
        {10, 10, 5, 10.5f, 0}, {12, 10, 6, 9, 0}, {10, 12, 3, 12.25f, 0}, {90, 90, 0, 80, 0}};
    // the 3 nearest of (11, 14): v = y1 − y2 = −0.5, 1, −0.25 → −0.25; the far one (v = 10)
    // is not among them, and u (5, 6, 7) is not what is asked for
    EXPECT_FLOAT_EQ(
        srs::neighbourhoodFlow(11, 14, support, {3, 1, 0.5}, srs::FlowComponent::Vertical), -0.25f);
    EXPECT_FLOAT_EQ(srs::neighbourhoodFlow(11, 14, support, {3, 1, 0.5}), 6.0f);
}
