#include "srs/scene/scene_encoder.hpp"

#include "srs/depth/dense_flow.hpp"
#include "srs/depth/flow_consistency.hpp"
#include "srs/depth/flow_refinement.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"
#include "srs/image/image_io.hpp"
#include "srs/parallel_for.hpp"
#include "srs/scene/encoding_memory.hpp"
#include "srs/stage_timer.hpp"

namespace srs {

namespace {

std::uint64_t channelSeed(std::uint64_t seed, int channel) {
    return seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(channel) + 1;
}

const char* const kChannelNames[3] = {"H", "S", "V"};

}  // namespace

SceneCapture loadSceneCapture(const std::filesystem::path& f1, const std::filesystem::path& f2,
                              const ImageLimits& limits) {
    SceneCapture c;
    const auto first = readImage(f1, limits);
    c.warnings = first.warnings;
    c.f1 = first.bgr;
    c.f1Path = f1;
    c.greyscale = first.greyscale;
    if (!f2.empty()) {
        const auto second = readImage(f2, limits);
        c.warnings.insert(c.warnings.end(), second.warnings.begin(), second.warnings.end());
        if (second.bgr.size() != first.bgr.size())
            throwBadInput("frames of different sizes: " + f1.string() + " is " +
                          std::to_string(first.bgr.cols) + "x" + std::to_string(first.bgr.rows) +
                          ", " + f2.string() + " is " + std::to_string(second.bgr.cols) + "x" +
                          std::to_string(second.bgr.rows));
        c.f2 = second.bgr;
        c.f2Path = f2;
        c.greyscale = c.greyscale && second.greyscale;
    }
    return c;
}

SceneCapture loadSceneCapture(const std::vector<std::filesystem::path>& frames,
                              const std::string& scene, const ImageLimits& limits) {
    if (frames.empty() || frames.size() > 2)
        throwBadInput(scene + ": a scene has one or two frames (f1[, f2]), not " +
                      std::to_string(frames.size()));
    return loadSceneCapture(frames[0], frames.size() > 1 ? frames[1] : std::filesystem::path(),
                            limits);
}

EncodingOptions EncodingOptions::fromVariant(const Variant& v, std::uint64_t seed) {
    EncodingOptions o;
    o.channels = v.channels;
    o.useRoi = v.useRoi;
    o.useDepthWeight = v.useDepthWeight;
    o.seed = seed;
    return o;
}

namespace {

/// Indices of the `limit` strongest keypoints (all when limit >= size), in detection order.
std::vector<int> strongest(const SurfResult& r, int limit) {
    std::vector<int> idx(r.keypoints.size());
    for (std::size_t i = 0; i < idx.size(); ++i)
        idx[i] = static_cast<int>(i);
    if (limit > 0 && idx.size() > static_cast<std::size_t>(limit)) {
        std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
            return r.keypoints[static_cast<std::size_t>(a)].response >
                   r.keypoints[static_cast<std::size_t>(b)].response;
        });
        idx.resize(static_cast<std::size_t>(limit));
        std::sort(idx.begin(), idx.end());
    }
    return idx;
}

cv::Mat descriptorRows(const cv::Mat& descriptors, const std::vector<int>& rows) {
    cv::Mat out(static_cast<int>(rows.size()), descriptors.cols, CV_32F);
    for (std::size_t r = 0; r < rows.size(); ++r)
        descriptors.row(rows[r]).copyTo(out.row(static_cast<int>(r)));
    return out;
}

/// Where a pass reads its flows from (depth.flow_source); inactive: SURF's matches.
struct DenseFlowReading {
    const DenseFlowField* field = nullptr;  ///< dense, surf_and_dense
    DenseFlowParameters parameters;
    bool withSurf = false;  ///< surf_and_dense: trusted only where the SURF match agrees
    float agreementPx = 1.0f;
    bool tracked = false;  ///< tracked: LK from the SURF match, both ways
    TrackedFlowParameters tracking;
    const cv::Mat* grey1 = nullptr;  ///< 8-bit frames for LK
    const cv::Mat* grey2 = nullptr;
    [[nodiscard]] bool active() const { return field != nullptr || tracked; }
};

/// The flows of `candidates` read from the dense flow at their f1 positions
/// (or tracked by LK from their SURF match): accepted where the
/// forward-backward check passes (and, with SURF, where the matched f2
/// keypoint agrees); those not `verified` are left as they are.
RefinedFlows readDenseFlows(std::span<const FlowCorrespondence> candidates,
                            const std::vector<unsigned char>& verified,
                            const DenseFlowReading& dense) {
    RefinedFlows r;
    r.flows.assign(candidates.begin(), candidates.end());
    r.accepted.assign(candidates.size(), 1);
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < candidates.size(); ++i)
        if (i < verified.size() && verified[i])
            todo.push_back(i);
    std::vector<DenseFlowSample> samples(todo.size());
    if (dense.tracked) {
        std::vector<FlowCorrespondence> some;
        some.reserve(todo.size());
        for (std::size_t i : todo)
            some.push_back(candidates[i]);
        samples = trackFlows(*dense.grey1, *dense.grey2, some, dense.tracking);
    } else {
        for (std::size_t k = 0; k < todo.size(); ++k)
            samples[k] = sampleDenseFlow(*dense.field, candidates[todo[k]].x1,
                                         candidates[todo[k]].y1, dense.parameters);
    }
    for (std::size_t k = 0; k < todo.size(); ++k) {
        auto& c = r.flows[todo[k]];
        const DenseFlowSample& s = samples[k];
        const bool agrees = !dense.withSurf || std::abs(s.x2 - c.x2) <= dense.agreementPx;
        r.accepted[todo[k]] = s.trusted && agrees ? 1 : 0;
        c.x2 = s.x2;
        c.y2 = s.y2;
    }
    return r;
}

/// Matches the f1 keypoints `rows1` with the f2 keypoints `rows2` of one
/// channel, verifies them by RANSAC and appends the verified flows.
void matchFlows(const SurfResult& k1, const SurfResult& k2, const std::vector<int>& rows1,
                const std::vector<int>& rows2, Channel channel, const FeatureParameters& fp,
                std::uint64_t seed, const cv::Mat& grey1, const cv::Mat& grey2,
                const FlowRefinementParameters& refinement, const DenseFlowReading& dense,
                ChannelFlow& flow, std::vector<FlowCorrespondence>& correspondences,
                std::vector<Channel>* channels, std::vector<std::string>& warnings) {
    flow.correspondenceOf.assign(k1.keypoints.size(), -1);
    if (rows1.empty() || rows2.empty())
        return;
    flow.matches = matchDescriptors(descriptorRows(k1.descriptors, rows1),
                                    descriptorRows(k2.descriptors, rows2), fp.dRatio);
    // report indices of keypoints1 / keypoints2, not of the subsets
    for (auto& m : flow.matches.matches) {
        m.index1 = rows1[static_cast<std::size_t>(m.index1)];
        m.index2 = rows2[static_cast<std::size_t>(m.index2)];
    }
    std::vector<cv::Point2f> p1, p2;
    for (const auto& m : flow.matches.matches) {
        const auto& a = k1.keypoints[static_cast<std::size_t>(m.index1)];
        const auto& b = k2.keypoints[static_cast<std::size_t>(m.index2)];
        p1.emplace_back(a.x, a.y);
        p2.emplace_back(b.x, b.y);
    }
    flow.epipolar = verifyEpipolar(p1, p2, fp, seed);
    // x2 refined along the epipolar line; a poor correlation drops the flow
    std::vector<FlowCorrespondence> candidates;
    for (std::size_t i = 0; i < p1.size(); ++i)
        candidates.push_back({p1[i].x, p1[i].y, p2[i].x, p2[i].y, -1});
    const RefinedFlows refined = dense.active()
                                     ? readDenseFlows(candidates, flow.epipolar.inliers, dense)
                                     : refineFlows(grey1, grey2, candidates, refinement);
    for (std::size_t i = 0; i < flow.matches.matches.size(); ++i) {
        if (!flow.epipolar.inliers[i])
            continue;
        if (!refined.accepted[i]) {
            flow.epipolar.inliers[i] = 0;
            --flow.epipolar.inlierCount;
            ++flow.poorlyCorrelated;
            continue;
        }
        p2[i] = cv::Point2f(refined.flows[i].x2, refined.flows[i].y2);
        const auto& m = flow.matches.matches[i];
        flow.correspondenceOf[static_cast<std::size_t>(m.index1)] =
            static_cast<int>(correspondences.size());
        correspondences.push_back({p1[i].x, p1[i].y, p2[i].x, p2[i].y, m.index1});
        if (channels)
            channels->push_back(channel);
    }
    if (!flow.epipolar.ransacRan && !flow.matches.matches.empty())
        warnings.push_back(std::string("channel ") + kChannelNames[static_cast<int>(channel)] +
                           ": " + flow.epipolar.skippedReason);
}

/// Mean distance of points from their centroid (the scale of Hartley's normalisation).
double meanDistanceFromCentroid(const std::vector<FlowCorrespondence>& c, bool second) {
    if (c.empty())
        return 0.0;
    double cx = 0, cy = 0;
    for (const auto& f : c) {
        cx += second ? f.x2 : f.x1;
        cy += second ? f.y2 : f.y1;
    }
    cx /= static_cast<double>(c.size());
    cy /= static_cast<double>(c.size());
    double d = 0;
    for (const auto& f : c)
        d += std::hypot((second ? f.x2 : f.x1) - cx, (second ? f.y2 : f.y1) - cy);
    return d / static_cast<double>(c.size());
}

/// One channel's flows, matched in parallel with the other channels.
struct ChannelOutput {
    std::vector<FlowCorrespondence> correspondences;
    std::vector<Channel> channels;
    std::vector<std::string> warnings;
};

/// What pass (b) reads besides one channel's keypoints and pass-(a) flows: the same
/// for the three channels.
struct SalientFlowContext {
    const FeatureParameters& features;
    /// every channel's pass-(a) flows, the neighbours a flow is checked against
    std::span<const FlowCorrespondence> consistencySupport;
    FlowConsistencyParameters consistency;
    const cv::Mat& grey1;
    const cv::Mat& grey2;
    FlowRefinementParameters refinement;
    bool replaceInconsistent = false;  ///< depth.replace_inconsistent_flows
    bool keepWithoutDepth = false;     ///< depth.keep_unreliable_without_depth
    int rowFromNeighbours = 0;         ///< depth.refine_row_neighbours
    const DenseFlowReading& dense;
};

/// Pass (b) for one channel: the salient f1 keypoints `rows1` against all of f2
/// (mutual-ratio matching), each pair kept only if its f2 keypoint's best f1
/// keypoint among ALL of f1 is the same (a one-to-one check as strong as
/// whole-frame matching), then verified against pass (a)'s fundamental matrix
/// of the channel with the RANSAC tolerance (the squared Sampson distance in
/// Hartley-normalised units, here converted with pass (a)'s point scale). When
/// pass (a) found no F, RANSAC runs on these matches.
void matchSalientFlows(const SurfResult& k1, const SurfResult& k2, const std::vector<int>& rows1,
                       Channel channel, std::uint64_t seed, const ChannelFlow& passA,
                       const std::vector<FlowCorrespondence>& passACorrespondences,
                       const SalientFlowContext& context, ChannelFlow& flow, ChannelOutput& out) {
    const FeatureParameters& fp = context.features;
    const std::span<const FlowCorrespondence> consistencySupport = context.consistencySupport;
    const FlowConsistencyParameters& consistency = context.consistency;
    const DenseFlowReading& dense = context.dense;
    const int rowFromNeighbours = context.rowFromNeighbours;
    std::vector<FlowCorrespondence>& correspondences = out.correspondences;
    std::vector<Channel>& channels = out.channels;
    std::vector<std::string>& warnings = out.warnings;
    flow.correspondenceOf.assign(k1.keypoints.size(), -1);
    if (rows1.empty() || k2.keypoints.empty())
        return;
    std::vector<int> all2(k2.keypoints.size());
    for (std::size_t i = 0; i < all2.size(); ++i)
        all2[i] = static_cast<int>(i);
    const MatchResult forward =
        matchDescriptors(descriptorRows(k1.descriptors, rows1), k2.descriptors, fp.dRatio);
    // reverse check against every f1 keypoint
    std::vector<DescriptorMatch> kept;
    if (!forward.matches.empty()) {
        std::vector<int> partners;
        for (const auto& m : forward.matches)
            partners.push_back(m.index2);
        // m x N1 dot products (Eigen's blocked product: cv::Mat's gemm took 4x longer)
        using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
        const cv::Mat b = descriptorRows(k2.descriptors, partners);
        const Eigen::Map<const RowMatrix> all1(k1.descriptors.ptr<float>(), k1.descriptors.rows,
                                               k1.descriptors.cols);
        const Eigen::Map<const RowMatrix> some2(b.ptr<float>(), b.rows, b.cols);
        const RowMatrix dots = some2 * all1.transpose();  // m x N1
        for (std::size_t q = 0; q < forward.matches.size(); ++q) {
            Eigen::Index best = 0;
            dots.row(static_cast<Eigen::Index>(q)).maxCoeff(&best);  // the first of equal maxima
            auto m = forward.matches[q];
            m.index1 = rows1[static_cast<std::size_t>(m.index1)];
            if (best == m.index1)
                kept.push_back(m);
        }
    }
    flow.matches = forward;
    flow.matches.matches = kept;
    std::vector<cv::Point2f> p1, p2;
    for (const auto& m : kept) {
        const auto& a = k1.keypoints[static_cast<std::size_t>(m.index1)];
        const auto& b = k2.keypoints[static_cast<std::size_t>(m.index2)];
        p1.emplace_back(a.x, a.y);
        p2.emplace_back(b.x, b.y);
    }
    if (passA.epipolar.ransacRan) {
        const double d1 = meanDistanceFromCentroid(passACorrespondences, false);
        const double d2 = meanDistanceFromCentroid(passACorrespondences, true);
        const double scale = d1 > 0 && d2 > 0 ? 2.0 / (d1 * d2) : 0.0;  // (√2/d1)(√2/d2)
        flow.epipolar = EpipolarResult{};
        flow.epipolar.ransacRan = true;
        flow.epipolar.fundamental = passA.epipolar.fundamental;
        flow.epipolar.seed = seed;
        flow.epipolar.inliers.assign(kept.size(), 0);
        for (std::size_t i = 0; i < kept.size(); ++i) {
            const double d2px = sampsonDistanceSquared(passA.epipolar.fundamental, p1[i], p2[i]);
            if (d2px * scale < fp.ransacTolerance) {
                flow.epipolar.inliers[i] = 1;
                ++flow.epipolar.inlierCount;
            }
        }
    } else {
        flow.epipolar = verifyEpipolar(p1, p2, fp, seed);
        if (!flow.epipolar.ransacRan && !kept.empty())
            warnings.push_back(std::string("channel ") + kChannelNames[static_cast<int>(channel)] +
                               ": " + flow.epipolar.skippedReason);
    }
    // The epipolar line of a sideways pair is horizontal: a mismatch along it
    // passes. Refine x2 by ZNCC along the line (a poor correlation: a
    // mismatch), then keep a flow only when nearby pass-(a) flows agree with it.
    std::vector<FlowCorrespondence> candidates;
    for (std::size_t i = 0; i < kept.size(); ++i)
        candidates.push_back({p1[i].x, p1[i].y, p2[i].x, p2[i].y, kept[i].index1});
    FlowRefinementParameters salientRefinement = context.refinement;
    if (rowFromNeighbours > 0) {
        // y2 from the vertical flow of the pass-(a) flows around it: SURF's y2
        // of one keypoint is less precise, and on a near-horizontal edge a
        // y error becomes an x error in the alignment.
        FlowConsistencyParameters rowNeighbours = consistency;
        rowNeighbours.neighbours = rowFromNeighbours;
        for (auto& c : candidates) {
            const float v = neighbourhoodFlow(c.x1, c.y1, consistencySupport, rowNeighbours,
                                              FlowComponent::Vertical);
            if (!std::isnan(v))
                c.y2 = c.y1 - v;
        }
        salientRefinement.fixedRow = true;
    }
    RefinedFlows refined;
    std::vector<unsigned char> consistent;
    if (dense.active()) {  // the dense flow at the f1 keypoint instead of the matched f2 keypoint
        refined = readDenseFlows(candidates, flow.epipolar.inliers, dense);
        consistent.assign(candidates.size(), 1);
    } else {
        refined = refineFlows(context.grey1, context.grey2, candidates, salientRefinement);
        consistent = consistentFlows(refined.flows, consistencySupport, consistency);
    }
    for (std::size_t i = 0; i < kept.size(); ++i) {
        if (!flow.epipolar.inliers[i])
            continue;
        if (!refined.accepted[i] || !consistent[i]) {
            ++(dense.active()        ? flow.denseUntrusted
               : refined.accepted[i] ? flow.inconsistent
                                     : flow.poorlyCorrelated);
            // Its own flow is unreliable: give it the median flow of its
            // verified neighbours (replace), keep it with its depth unknown
            // (keepWithoutDepth), or drop it.
            const float u =
                context.replaceInconsistent
                    ? neighbourhoodFlow(p1[i].x, p1[i].y, consistencySupport, consistency)
                    : std::numeric_limits<float>::quiet_NaN();
            if (std::isnan(u)) {
                flow.epipolar.inliers[i] = 0;  // reported as not verified
                --flow.epipolar.inlierCount;
                if (context.keepWithoutDepth) {
                    flow.correspondenceOf[static_cast<std::size_t>(kept[i].index1)] =
                        ChannelFlow::kWithoutDepth;
                    ++flow.keptWithoutDepth;
                }
                continue;
            }
            ++flow.replaced;
            p2[i].x = p1[i].x - u;
        } else {
            p2[i] = cv::Point2f(refined.flows[i].x2, refined.flows[i].y2);
        }
        flow.correspondenceOf[static_cast<std::size_t>(kept[i].index1)] =
            static_cast<int>(correspondences.size());
        correspondences.push_back({p1[i].x, p1[i].y, p2[i].x, p2[i].y, kept[i].index1});
        channels.push_back(channel);
    }
}

/// Appends a channel's flows to the pooled ones; its correspondenceOf indices
/// were into its own buffer and now point into the pool.
void mergeChannel(ChannelOutput& out, ChannelFlow& flow,
                  std::vector<FlowCorrespondence>& correspondences, std::vector<Channel>* channels,
                  std::vector<std::string>& warnings) {
    const int offset = static_cast<int>(correspondences.size());
    for (int& j : flow.correspondenceOf)
        if (j >= 0)
            j += offset;
    correspondences.insert(correspondences.end(), out.correspondences.begin(),
                           out.correspondences.end());
    if (channels)
        channels->insert(channels->end(), out.channels.begin(), out.channels.end());
    warnings.insert(warnings.end(), out.warnings.begin(), out.warnings.end());
}

/// The pixel of a frame of `size` nearest to a keypoint (clamped into the frame).
cv::Point nearestPixel(const SurfKeypoint& k, cv::Size size) {
    return {std::clamp(static_cast<int>(std::lround(k.x)), 0, size.width - 1),
            std::clamp(static_cast<int>(std::lround(k.y)), 0, size.height - 1)};
}

/// The keypoint budget (features.keypoint_budget_min/max) on the salient
/// keypoints of each channel: fewer than min in the ROIs are made up by the
/// keypoints outside them with the largest S_dm (then response); more than max
/// keep the max strongest. Both in detection order afterwards.
void applyKeypointBudget(SceneEncoding& e, const FeatureParameters& fp, bool useRoi,
                         std::array<std::vector<int>, 3>& salient) {
    if (fp.keypointBudgetMin <= 0 && fp.keypointBudgetMax <= 0)
        return;
    const cv::Mat& sdm = e.saliency.depthWeightedFrame;
    for (std::size_t c = 0; c < 3; ++c) {
        const auto& k1 = e.keypoints1.channels[c].keypoints;
        auto& rows = salient[c];
        const auto minimum = static_cast<std::size_t>(std::max(0, fp.keypointBudgetMin));
        if (useRoi && rows.size() < minimum && rows.size() < k1.size()) {
            std::vector<char> inRoi(k1.size(), 0);
            for (const int i : rows)
                inRoi[static_cast<std::size_t>(i)] = 1;
            std::vector<std::pair<float, int>> outside;  // (S_dm, index)
            for (std::size_t i = 0; i < k1.size(); ++i) {
                if (inRoi[i])
                    continue;
                const float value =
                    sdm.empty() ? 0.0f : sdm.at<float>(nearestPixel(k1[i], sdm.size()));
                outside.emplace_back(value, static_cast<int>(i));
            }
            std::stable_sort(outside.begin(), outside.end(), [&](const auto& a, const auto& b) {
                if (a.first != b.first)
                    return a.first > b.first;
                return k1[static_cast<std::size_t>(a.second)].response >
                       k1[static_cast<std::size_t>(b.second)].response;
            });
            const std::size_t add = std::min(outside.size(), minimum - rows.size());
            for (std::size_t j = 0; j < add; ++j)
                rows.push_back(outside[j].second);
            std::sort(rows.begin(), rows.end());
            e.budgetAddedOutsideRois[c] = static_cast<int>(add);
        }
        const auto maximum = static_cast<std::size_t>(std::max(0, fp.keypointBudgetMax));
        if (maximum > 0 && rows.size() > maximum) {
            std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) {
                return k1[static_cast<std::size_t>(a)].response >
                       k1[static_cast<std::size_t>(b)].response;
            });
            e.budgetDroppedByMax[c] = static_cast<int>(rows.size() - maximum);
            rows.resize(maximum);
            std::sort(rows.begin(), rows.end());
        }
    }
}

/// A working-pixel position (pixel centres at integers) in original pixels.
float toOriginal(float v, double scale) {
    return static_cast<float>((static_cast<double>(v) + 0.5) * scale - 0.5);
}

/// Everything drawn over f1 or f2 goes back to the original frame's pixels:
/// keypoints, correspondences, ROIs, L_m and (`maps`) the frame-resolution maps.
void mapToOriginalPixels(SceneEncoding& e, cv::Size original, bool maps) {
    const double sx = static_cast<double>(original.width) / e.workingSize.width;
    const double sy = static_cast<double>(original.height) / e.workingSize.height;
    const double ss = std::sqrt(sx * sy);
    e.toOriginalScale = {sx, sy};
    const auto mapKeypoint = [&](auto& kp) {  // a SurfKeypoint or a SceneKeypoint
        kp.x = toOriginal(kp.x, sx);
        kp.y = toOriginal(kp.y, sy);
        kp.scale = static_cast<float>(kp.scale * ss);
    };
    for (ChannelKeypoints* k : {&e.keypoints1, &e.keypoints2})
        for (auto& channel : k->channels)
            for (auto& kp : channel.keypoints)
                mapKeypoint(kp);
    for (auto* list : {&e.correspondences, &e.proximityCorrespondences})
        for (auto& f : *list) {
            f.x1 = toOriginal(f.x1, sx);
            f.y1 = toOriginal(f.y1, sy);
            f.x2 = toOriginal(f.x2, sx);
            f.y2 = toOriginal(f.y2, sy);
        }
    for (auto& m : e.cell.channels)
        for (auto& kp : m.keypoints)
            mapKeypoint(kp);
    e.cell.frameSize = original;
    auto resized = [&](cv::Mat& m, int interpolation) {
        if (maps && !m.empty() && m.size() == e.workingSize)
            cv::resize(cv::Mat(m), m, original, 0, 0, interpolation);
    };
    for (auto& roi : e.rois.rois) {
        const int x0 = static_cast<int>(std::floor(roi.box.x * sx));
        const int y0 = static_cast<int>(std::floor(roi.box.y * sy));
        const int x1 = static_cast<int>(std::ceil((roi.box.x + roi.box.width) * sx));
        const int y1 = static_cast<int>(std::ceil((roi.box.y + roi.box.height) * sy));
        roi.box =
            cv::Rect(x0, y0, x1 - x0, y1 - y0) & cv::Rect(0, 0, original.width, original.height);
        roi.area = static_cast<int>(std::lround(roi.area * sx * sy));
    }
    resized(e.rois.labels, cv::INTER_NEAREST);
    resized(e.rois.filledFrame, cv::INTER_NEAREST);
    resized(e.rois.perimeters, cv::INTER_NEAREST);
    resized(e.saliency.saliencyFrame, cv::INTER_LINEAR);
    resized(e.saliency.depthWeightedFrame, cv::INTER_LINEAR);
    if (maps)
        e.saliency.frameSize = original;
    for (auto* depth : {&e.depth, &e.proximityDepth})
        if (depth->has_value()) {
            resized((*depth)->denseProximity, cv::INTER_LINEAR);
            resized((*depth)->sparseProximity, cv::INTER_NEAREST);
        }
}

}  // namespace

cv::Size workingSizeFor(cv::Size frame, int longSide) {
    const int current = std::max(frame.width, frame.height);
    if (longSide <= 0 || current <= 0 || current == longSide)
        return frame;
    const double scale = static_cast<double>(longSide) / current;
    return {std::max(1, static_cast<int>(std::lround(frame.width * scale))),
            std::max(1, static_cast<int>(std::lround(frame.height * scale)))};
}

namespace {

/// The encoder's concurrent stage as a task graph: whole-frame SURF per channel of f1
/// (and f2), S_m of f1, the dense flow both ways; then pass (a) of each channel, after
/// its two frames' SURF (and the dense flow when pass (a) reads it). The larger tasks
/// come first: V and S hold the most keypoints, H the fewest.
enum class TaskKind { Surf, SaliencyMap, DenseFlow, PassA };
struct EncodingTask {
    TaskKind kind;
    int frame;    ///< Surf, DenseFlow (0: f1 → f2)
    int channel;  ///< Surf, PassA
};
struct EncodingTaskGraph {
    std::vector<EncodingTask> tasks;
    std::vector<std::vector<std::size_t>> after;  ///< parallelForAfter's dependencies
    int concurrentTasks = 0;                      ///< the tasks before the pass-(a) ones
};

EncodingTaskGraph encodingTaskGraph(const EncodingOptions& options, const HsvChannels& hsv1,
                                    int frameCount, bool denseFlow, bool isPair,
                                    bool passAReadsDenseFlow) {
    EncodingTaskGraph g;
    std::array<std::vector<std::size_t>, 3> surfTasksOf;  // per channel
    for (const int c : {2, 1, 0}) {
        const auto cu = static_cast<std::size_t>(c);
        if (!options.channels[cu] || !hsv1.has(static_cast<Channel>(c)))
            continue;
        for (int f = 0; f < frameCount; ++f) {
            surfTasksOf[cu].push_back(g.tasks.size());
            g.tasks.push_back({TaskKind::Surf, f, c});
            g.after.emplace_back();
        }
    }
    g.tasks.push_back({TaskKind::SaliencyMap, 0, -1});
    g.after.emplace_back();
    std::vector<std::size_t> denseTasks;
    if (denseFlow)
        for (int f = 0; f < 2; ++f) {
            denseTasks.push_back(g.tasks.size());
            g.tasks.push_back({TaskKind::DenseFlow, f, -1});
            g.after.emplace_back();
        }
    g.concurrentTasks = static_cast<int>(g.tasks.size());
    if (isPair)
        for (const int c : {2, 1, 0})
            if (!surfTasksOf[static_cast<std::size_t>(c)].empty()) {
                g.tasks.push_back({TaskKind::PassA, 0, c});
                g.after.push_back(surfTasksOf[static_cast<std::size_t>(c)]);
                if (passAReadsDenseFlow)
                    g.after.back().insert(g.after.back().end(), denseTasks.begin(),
                                          denseTasks.end());
            }
    return g;
}

/// How pass (b) reads the salient keypoints' flow from the dense flow (or from LK
/// tracking), as depth.flow_source and the dense_* parameters say; the field is set later.
DenseFlowReading denseFlowReadingOf(const DepthParameters& dp, const cv::Mat& grey1,
                                    const cv::Mat& grey2) {
    DenseFlowReading r;
    r.parameters.preset = dp.denseFlowPreset;
    r.parameters.finestScale = dp.denseFlowFinestScale;
    r.parameters.patchStride = dp.denseFlowPatchStride;
    r.parameters.descentIterations = dp.denseFlowDescentIterations;
    r.parameters.refinementIterations = dp.denseFlowRefinementIterations;
    r.parameters.backwardFinestScale = dp.denseBackwardFinestScale;
    r.parameters.forwardBackwardTolerancePx = dp.denseForwardBackwardPx;
    r.parameters.sampleRadius = dp.denseSampleRadius;
    r.withSurf = dp.flowSource == FlowSource::SurfAndDense;
    r.agreementPx = static_cast<float>(dp.denseAgreementPx);
    r.grey1 = &grey1;
    r.grey2 = &grey2;
    r.tracked = dp.flowSource == FlowSource::Tracked;
    r.tracking.forwardBackwardTolerancePx = dp.denseForwardBackwardPx;
    return r;
}

/// The warning when more than half of the verified salient keypoints' dense flows were not
/// trusted (their depth is then unknown), or nothing.
std::optional<std::string> untrustedDenseFlowWarning(const std::array<ChannelFlow, 3>& flows,
                                                     const DenseFlowReading& dense) {
    int untrusted = 0, verified = 0;
    for (const auto& f : flows) {
        untrusted += f.denseUntrusted;
        verified += f.denseUntrusted + f.epipolar.inlierCount;
    }
    if (verified == 0 || 2 * untrusted <= verified)
        return std::nullopt;
    return "the dense flow " + std::string(dense.tracked ? "tracking" : "(DIS, both ways)") +
           " failed its forward-backward check" +
           (dense.withSurf ? " or disagreed with the SURF match" : "") + " at " +
           std::to_string(untrusted) + " of " + std::to_string(verified) +
           " verified salient keypoints: their depth is unknown" +
           (untrusted == verified ? " (flows too long for the dense flow: a baseline "
                                    "too wide, or a surface without texture?)"
                                  : "");
}

/// The Scene matrices m_s^c (eq 6.1): the salient keypoints of each channel with their
/// d_prox after AHC (NaN: kept with the depth unknown; a keypoint whose flow was dropped is
/// left out of a scene with depth), and their descriptors in the cell's storage.
void fillSceneMatrices(SceneEncoding& e, const std::array<std::vector<int>, 3>& salient,
                       bool hasDepth, DescriptorStorage storage) {
    for (int c = 0; c < 3; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        const auto& k1 = e.keypoints1.channels[cu];
        auto& matrix = e.cell.channels[cu];
        std::vector<int> rows;
        for (int i : salient[cu]) {
            const auto& k = k1.keypoints[static_cast<std::size_t>(i)];
            float dProx = 0.0f;
            if (hasDepth) {
                const int j = e.flows[cu].correspondenceOf.empty()
                                  ? -1
                                  : e.flows[cu].correspondenceOf[static_cast<std::size_t>(i)];
                if (j == ChannelFlow::kWithoutDepth) {
                    dProx = std::numeric_limits<float>::quiet_NaN();  // its flow is unreliable: z
                                                                      // unknown
                } else {
                    if (j < 0 || e.depth->status[static_cast<std::size_t>(j)] != FlowStatus::Kept)
                        continue;
                    dProx =
                        static_cast<float>(e.depth->proximityAfterAhc[static_cast<std::size_t>(j)]);
                }
            }
            rows.push_back(i);
            e.sceneKeypointIndex[cu].push_back(i);
            matrix.keypoints.push_back({k.x, k.y, dProx, k.scale, k.response, k.orientation,
                                        static_cast<std::int8_t>(k.laplacian >= 0 ? 1 : -1)});
        }
        if (!rows.empty()) {
            matrix.descriptors = descriptorRows(k1.descriptors, rows);
            roundDescriptors(matrix.descriptors, storage);
        }
        e.keypointCounts[cu] = {static_cast<int>(k1.keypoints.size()),
                                static_cast<int>(salient[cu].size()),
                                static_cast<int>(matrix.keypoints.size())};
    }
}

}  // namespace

SceneEncoding encodeScene(const SceneCapture& input, const Parameters& parameters,
                          const EncodingOptions& options) {
    if (input.f1.empty())
        throwBadInput("encode: the first frame is empty");
    if (input.f1.type() != CV_8UC3)
        throwBadInput("encode: frames must be 8-bit BGR");
    if (input.isPair() && input.f2.size() != input.f1.size())
        throwBadInput("encode: frames of different sizes (" + input.f1Path.string() + ", " +
                      input.f2Path.string() + ")");
    requireEncodingMemory(
        input.f1.size(), input.isPair(), parameters,
        input.f1Path.string() + (input.isPair() ? " + " + input.f2Path.string() : std::string()));
    SceneEncoding e;
    e.options = options;
    e.warnings = input.warnings;  // what reading the frames accepted with a warning
    StageTimer timer(e.timingMs);
    const auto& fp = parameters.features;
    const int workers = resolveThreadCount(fp.threads);
    // The working resolution (features.working_long_side; 0: the frame as given).
    const cv::Size originalSize = input.f1.size();
    e.workingSize = workingSizeFor(originalSize, fp.workingLongSide);
    SceneCapture resampled;
    if (e.workingSize != originalSize) {
        resampled = input;
        const int interpolation =
            e.workingSize.area() < originalSize.area() ? cv::INTER_AREA : cv::INTER_LINEAR;
        cv::resize(input.f1, resampled.f1, e.workingSize, 0, 0, interpolation);
        if (input.isPair())
            cv::resize(input.f2, resampled.f2, e.workingSize, 0, 0, interpolation);
        timer.lap("working_resolution");
    }
    const SceneCapture& capture = e.workingSize != originalSize ? resampled : input;
    const cv::Size frameSize = capture.f1.size();

    // Whole-frame SURF per channel of f1 (and f2), detected once for both
    // passes; S_m of f1, which needs nothing else; pass (a) of each channel
    // as soon as its two frames are detected: all side by side, the larger
    // tasks first. Each task writes its own slot, so the result is the same
    // for any thread count.
    const int frameCount = capture.isPair() ? 2 : 1;
    const FlowRefinementParameters refinement{
        parameters.depth.refineRadius, parameters.depth.refineSearchPx,
        parameters.depth.refineMinCorrelation, parameters.depth.refineIterations};
    std::array<HsvChannels, 2> hsv;
    std::array<cv::Mat, 2> grey;  // for the flow refinement
    detail::parallelFor(frameCount, workers, [&](int f) {
        const cv::Mat& frame = f == 0 ? capture.f1 : capture.f2;
        hsv[static_cast<std::size_t>(f)] = toHsvChannels(frame, capture.greyscale, fp);
        if (capture.isPair() && refinement.radius > 0) {
            cv::cvtColor(frame, grey[static_cast<std::size_t>(f)], cv::COLOR_BGR2GRAY);
            grey[static_cast<std::size_t>(f)].convertTo(grey[static_cast<std::size_t>(f)], CV_32F);
        }
    });
    const cv::Mat& grey1 = grey[0];
    const cv::Mat& grey2 = grey[1];
    timer.lap("hsv");
    // Where the salient flows come from (depth.flow_source): the dense flow of
    // the pair both ways (two tasks of the graph below), or LK from the SURF
    // matches (tracked); pass (a) reads them too with dense_pass_a.
    const DepthParameters& dp = parameters.depth;
    DenseFlowReading denseB, denseA;
    std::array<cv::Mat, 2> grey8;
    if (capture.isPair() && dp.flowSource != FlowSource::Surf) {
        cv::cvtColor(capture.f1, grey8[0], cv::COLOR_BGR2GRAY);
        cv::cvtColor(capture.f2, grey8[1], cv::COLOR_BGR2GRAY);
        denseB = denseFlowReadingOf(dp, grey8[0], grey8[1]);
        if (!denseB.tracked) {
            e.denseFlow.emplace();  // both ways, in the task graph below
            e.denseFlow->parameters = denseB.parameters;
            denseB.field = &*e.denseFlow;
        }
        if (dp.densePassA)
            denseA = denseB;
    }

    const EncodingTaskGraph graph = encodingTaskGraph(
        options, hsv[0], frameCount, e.denseFlow.has_value(), capture.isPair(), denseA.active());
    const std::vector<EncodingTask>& tasks = graph.tasks;
    const int concurrentTasks = graph.concurrentTasks;
    FeatureParameters taskFeatures = fp;  // the threads left over go inside each SURF task
    taskFeatures.threads = std::max(1, (workers + concurrentTasks - 1) / concurrentTasks);
    if (fp.keypointBudgetMin > 0)  // the budget: enough whole-frame keypoints for the ROIs
        taskFeatures.surfMinKeypoints =
            std::max(fp.surfMinKeypoints, kWholeFrameBudgetFactor * fp.keypointBudgetMin);
    std::array<ChannelKeypoints*, 2> frameKeypoints{&e.keypoints1, &e.keypoints2};
    std::array<ChannelOutput, 3> passA;
    std::vector<double> taskMs(tasks.size(), 0.0);
    detail::parallelForAfter(graph.after, workers, [&](std::size_t t) {
        const auto start = std::chrono::steady_clock::now();
        const EncodingTask& task = tasks[t];
        const auto c = static_cast<std::size_t>(task.channel);
        if (task.kind == TaskKind::SaliencyMap) {
            e.saliency = computeSaliencyMap(capture.f1, parameters.saliency);
        } else if (task.kind == TaskKind::DenseFlow) {
            const auto from = static_cast<std::size_t>(task.frame);
            (from == 0 ? e.denseFlow->forward : e.denseFlow->backward) = denseFlowOneWay(
                grey8[from], grey8[1 - from],
                from == 0 ? denseB.parameters : backwardFlowParameters(denseB.parameters));
        } else if (task.kind == TaskKind::Surf) {
            const auto f = static_cast<std::size_t>(task.frame);
            frameKeypoints[f]->channels[c] =
                detectChannel(hsv[f], static_cast<Channel>(task.channel), taskFeatures);
            frameKeypoints[f]->computed[c] = true;
        } else {
            // Pass (a): the strongest keypoints' flow -> D_prox, D̂_prox.
            const auto& k1 = e.keypoints1.channels[c];
            const auto& k2 = e.keypoints2.channels[c];
            e.proximityKeypoints1[c] = strongest(k1, parameters.depth.flowKeypointsPerChannel);
            e.proximityKeypoints2[c] = strongest(k2, parameters.depth.flowKeypointsPerChannel);
            matchFlows(k1, k2, e.proximityKeypoints1[c], e.proximityKeypoints2[c],
                       static_cast<Channel>(task.channel), fp,
                       channelSeed(options.seed, task.channel), grey1, grey2, refinement, denseA,
                       e.proximityFlows[c], passA[c].correspondences, &passA[c].channels,
                       passA[c].warnings);
        }
        taskMs[t] = millisecondsSince(start);
    });
    for (int f = 0; f < frameCount; ++f) {
        ChannelKeypoints& k = *frameKeypoints[static_cast<std::size_t>(f)];
        k.greyscale = hsv[static_cast<std::size_t>(f)].greyscale;
        for (std::size_t c = 0; c < 3; ++c)
            if (!k.computed[c])
                k.channels[c].descriptors = cv::Mat(0, kSurfDescriptorSize, CV_32F);
    }
    for (std::size_t t = 0; t < tasks.size(); ++t) {
        const EncodingTask& task = tasks[t];
        e.taskMs[task.kind == TaskKind::SaliencyMap ? "saliency_map"
                 : task.kind == TaskKind::DenseFlow ? "dense_flow"
                 : task.kind == TaskKind::PassA     ? "match_pass_a"
                 : task.frame == 0                  ? "surf_f1"
                                                    : "surf_f2"] += taskMs[t];
    }
    timer.lap("surf_saliency_map_pass_a");

    bool proximityAvailable = false;
    bool pairUsable = capture.isPair();
    DepthParameters salientDepth = parameters.depth;  // pass (b): pass (a)'s direction
    if (capture.isPair()) {
        // the channels' flows merged in channel order
        std::vector<std::string> passWarnings;
        for (std::size_t c = 0; c < 3; ++c)
            mergeChannel(passA[c], e.proximityFlows[c], e.proximityCorrespondences,
                         &e.proximityChannel, passWarnings);
        for (const auto& w : passWarnings)
            e.warnings.push_back("D̂_prox flows: " + w);
        e.proximityDepth =
            estimateOrdinalDepth(e.proximityCorrespondences, frameSize, parameters.depth);
        timer.lap("depth_pass_a");
        for (const auto& w : e.proximityDepth->warnings)
            e.warnings.push_back("depth (D̂_prox): " + w);
        proximityAvailable = e.proximityDepth->hasDepth();
        salientDepth.cameraMovesRight = e.proximityDepth->motion;
        if (e.proximityDepth->motion == SidewaysMotion::Auto) {
            pairUsable = false;  // no direction: the scene is f1 alone
            e.warnings.push_back(
                e.proximityDepth->verticalMotion
                    ? "the pair moved vertically, not sideways: encoded as a single frame (f1 "
                      "alone), without depth"
                    : "the sideways direction of the pair is ambiguous: encoded as a single frame "
                      "(f1 alone), without depth");
        } else if (!proximityAvailable) {
            e.warnings.push_back("no usable f1→f2 flow: no D̂_prox, S_dm = S_m");
        }
    }

    // S_dm = D̂_prox × S_m (eq 4.5) and the ROIs L_m.
    const bool weight =
        proximityAvailable && options.useDepthWeight && parameters.saliency.depthWeighting;
    weightByProximity(e.saliency, weight ? e.proximityDepth->denseProximity : cv::Mat(),
                      parameters.saliency);
    timer.lap("depth_weighting");
    e.rois = extractSalientRois(e.saliency.depthWeighted, frameSize, parameters.saliency);
    timer.lap("rois");
    if (options.useRoi && e.rois.rois.empty())
        e.warnings.push_back("no salient ROI was found: the scene has no salient-SURF keypoints");

    // Pass (b): the f1 keypoints inside L_m, their own flow and d_prox.
    const cv::Mat& labels = e.rois.labels;
    std::array<std::vector<int>, 3> salient;
    for (int c = 0; c < 3; ++c) {
        const auto& k1 = e.keypoints1.channels[static_cast<std::size_t>(c)];
        for (std::size_t i = 0; i < k1.keypoints.size(); ++i) {
            const auto& k = k1.keypoints[i];
            if (options.useRoi &&
                (labels.empty() || labels.at<std::uint16_t>(nearestPixel(k, frameSize)) == 0))
                continue;
            salient[static_cast<std::size_t>(c)].push_back(static_cast<int>(i));
        }
    }
    applyKeypointBudget(e, fp, options.useRoi, salient);
    bool hasDepth = false;
    FlowConsistencyParameters consistency;
    consistency.neighbours = parameters.depth.consistencyNeighbours;
    consistency.minSupport = parameters.depth.consistencySupport;
    consistency.tolerancePx = parameters.depth.consistencyTolerancePx;
    consistency.gradient = parameters.depth.consistencyGradient;
    if (pairUsable) {
        const SalientFlowContext context{fp,
                                         e.proximityCorrespondences,
                                         consistency,
                                         grey1,
                                         grey2,
                                         refinement,
                                         parameters.depth.replaceInconsistentFlows,
                                         parameters.depth.keepUnreliableWithoutDepth,
                                         parameters.depth.refineRowNeighbours,
                                         denseB};
        std::array<ChannelOutput, 3> passB;
        detail::parallelFor(3, workers, [&](int c) {
            const auto cu = static_cast<std::size_t>(c);
            if (!e.keypoints1.computed[cu])
                return;
            matchSalientFlows(e.keypoints1.channels[cu], e.keypoints2.channels[cu], salient[cu],
                              static_cast<Channel>(c), channelSeed(options.seed, c + 3),
                              e.proximityFlows[cu], passA[cu].correspondences, context, e.flows[cu],
                              passB[cu]);
        });
        for (std::size_t c = 0; c < 3; ++c)
            mergeChannel(passB[c], e.flows[c], e.correspondences, &e.correspondenceChannel,
                         e.warnings);
        if (denseB.active())
            if (auto warning = untrustedDenseFlowWarning(e.flows, denseB))
                e.warnings.push_back(std::move(*warning));
        timer.lap("match_pass_b");
        e.depth = estimateOrdinalDepth(e.correspondences, frameSize, salientDepth);
        timer.lap("depth_pass_b");
        for (const auto& w : e.depth->warnings)
            e.warnings.push_back("depth: " + w);
        hasDepth = e.depth->hasDepth();
        if (!hasDepth)
            e.warnings.push_back(
                "no usable flow of the salient keypoints: the scene is encoded without depth (z "
                "unavailable)");
    }

    SceneCell& cell = e.cell;
    cell.hasDepth = hasDepth;
    cell.greyscale = e.keypoints1.greyscale;
    cell.frameSize = frameSize;
    cell.workingSize = frameSize;
    cell.motion = hasDepth ? e.depth->motion : SidewaysMotion::Auto;
    cell.parametersHash = encodingHash(parameters);
    cell.parametersJson = toJson(parameters, -1);
    cell.descriptorStorage = fp.descriptorStorage;
    fillSceneMatrices(e, salient, hasDepth, fp.descriptorStorage);
    timer.lap("scene_matrix");
    if (e.workingSize != originalSize) {
        mapToOriginalPixels(e, originalSize, options.frameResolutionMaps);
        timer.lap("to_original_pixels");
    }
    if (cell.keypointCount() == 0)
        e.warnings.push_back("the Scene cell has no keypoints");
    cell.warnings = e.warnings;
    return e;
}

SceneCell encodeSceneCell(const SceneCapture& capture, const Parameters& parameters,
                          EncodingOptions options) {
    options.frameResolutionMaps = false;
    return encodeScene(capture, parameters, options).cell;
}

}  // namespace srs
