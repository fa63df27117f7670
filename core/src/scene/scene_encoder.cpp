#include "srs/scene/scene_encoder.hpp"

#include <chrono>
#include <cmath>

#include "srs/error.hpp"
#include "srs/image/image_io.hpp"

namespace srs {

namespace {

class StageTimer {
public:
    explicit StageTimer(std::map<std::string, double>& out) : out_(out) {}
    void lap(const std::string& stage) {
        const auto now = std::chrono::steady_clock::now();
        out_[stage] += std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
    }

private:
    std::map<std::string, double>& out_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

std::uint64_t channelSeed(std::uint64_t seed, int channel) {
    return seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(channel) + 1;
}

const char* const kChannelNames[3] = {"H", "S", "V"};

}  // namespace

SceneCapture loadSceneCapture(const std::filesystem::path& f1, const std::filesystem::path& f2) {
    SceneCapture c;
    const auto first = readImage(f1);
    c.f1 = first.bgr;
    c.f1Path = f1;
    c.greyscale = first.greyscale;
    if (!f2.empty()) {
        const auto second = readImage(f2);
        if (second.bgr.size() != first.bgr.size())
            throwBadInput("frames of different sizes: " + f1.string() + " is " +
                          std::to_string(first.bgr.cols) + "x" + std::to_string(first.bgr.rows) + ", " +
                          f2.string() + " is " + std::to_string(second.bgr.cols) + "x" +
                          std::to_string(second.bgr.rows));
        c.f2 = second.bgr;
        c.f2Path = f2;
        c.greyscale = c.greyscale && second.greyscale;
    }
    return c;
}

EncodingOptions EncodingOptions::fromVariant(const Variant& v, std::uint64_t seed) {
    EncodingOptions o;
    o.channels = v.channels;
    o.useRoi = v.useRoi;
    o.useDepthWeight = v.useDepthWeight;
    o.seed = seed;
    return o;
}

SceneEncoding encodeScene(const SceneCapture& capture, const Parameters& parameters,
                          const EncodingOptions& options) {
    if (capture.f1.empty()) throwBadInput("encode: the first frame is empty");
    if (capture.f1.type() != CV_8UC3) throwBadInput("encode: frames must be 8-bit BGR");
    if (capture.isPair() && capture.f2.size() != capture.f1.size())
        throwBadInput("encode: frames of different sizes (" + capture.f1Path.string() + ", " +
                      capture.f2Path.string() + ")");
    SceneEncoding e;
    e.options = options;
    StageTimer timer(e.timingMs);
    const cv::Size frameSize = capture.f1.size();
    const auto& fp = parameters.features;

    // Pass (a): whole-frame SURF per channel in f1 (and f2).
    e.keypoints1 = detectChannelKeypoints(capture.f1, capture.greyscale, fp, {}, options.channels);
    timer.lap("surf_f1");
    bool hasDepth = false;
    if (capture.isPair()) {
        e.keypoints2 = detectChannelKeypoints(capture.f2, capture.greyscale, fp, {}, options.channels);
        timer.lap("surf_f2");
        for (int c = 0; c < 3; ++c) {
            auto& flow = e.flows[static_cast<std::size_t>(c)];
            const auto& k1 = e.keypoints1.channels[static_cast<std::size_t>(c)];
            const auto& k2 = e.keypoints2.channels[static_cast<std::size_t>(c)];
            flow.correspondenceOf.assign(k1.keypoints.size(), -1);
            if (!e.keypoints1.computed[static_cast<std::size_t>(c)] || k1.keypoints.empty() ||
                k2.keypoints.empty())
                continue;
            flow.matches = matchDescriptors(k1.descriptors, k2.descriptors, fp.dRatio);
            std::vector<cv::Point2f> p1, p2;
            for (const auto& m : flow.matches.matches) {
                const auto& a = k1.keypoints[static_cast<std::size_t>(m.index1)];
                const auto& b = k2.keypoints[static_cast<std::size_t>(m.index2)];
                p1.emplace_back(a.x, a.y);
                p2.emplace_back(b.x, b.y);
            }
            flow.epipolar = verifyEpipolar(p1, p2, fp, channelSeed(options.seed, c));
            for (std::size_t i = 0; i < flow.matches.matches.size(); ++i) {
                if (!flow.epipolar.inliers[i]) continue;
                const auto& m = flow.matches.matches[i];
                flow.correspondenceOf[static_cast<std::size_t>(m.index1)] =
                    static_cast<int>(e.correspondences.size());
                e.correspondences.push_back({p1[i].x, p1[i].y, p2[i].x, p2[i].y, m.index1});
                e.correspondenceChannel.push_back(static_cast<Channel>(c));
            }
            if (!flow.epipolar.ransacRan && !flow.matches.matches.empty())
                e.warnings.push_back(std::string("channel ") + kChannelNames[c] + ": " +
                                     flow.epipolar.skippedReason);
        }
        timer.lap("match_f1_f2");
        e.depth = estimateOrdinalDepth(e.correspondences, frameSize, parameters.depth);
        timer.lap("depth");
        for (const auto& w : e.depth->warnings) e.warnings.push_back("depth: " + w);
        hasDepth = e.depth->hasDepth();
        if (!hasDepth)
            e.warnings.push_back("no usable f1→f2 flow: the scene is encoded without depth (z unavailable)");
    }

    // S_m, D̂_prox, S_dm and the ROIs L_m.
    const bool weight = hasDepth && options.useDepthWeight && parameters.saliency.depthWeighting;
    e.saliency = computeSaliency(capture.f1, parameters.saliency,
                                 weight ? e.depth->denseProximity : cv::Mat());
    timer.lap("saliency");
    e.rois = extractSalientRois(e.saliency.depthWeighted, frameSize, parameters.saliency);
    timer.lap("rois");
    if (options.useRoi && e.rois.rois.empty())
        e.warnings.push_back("no salient ROI was found: the scene has no salient-SURF keypoints");

    // Pass (b): salient-SURF keypoints with their own d_prox.
    SceneCell& cell = e.cell;
    cell.hasDepth = hasDepth;
    cell.greyscale = e.keypoints1.greyscale;
    cell.frameSize = frameSize;
    cell.parametersHash = encodingHash(parameters);
    cell.parametersJson = toJson(parameters, -1);
    const cv::Mat& labels = e.rois.labels;
    for (int c = 0; c < 3; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        const auto& k1 = e.keypoints1.channels[cu];
        auto& matrix = cell.channels[cu];
        std::vector<int> rows;
        int inRoi = 0;
        for (std::size_t i = 0; i < k1.keypoints.size(); ++i) {
            const auto& k = k1.keypoints[i];
            if (options.useRoi) {
                const int x = std::clamp(static_cast<int>(std::lround(k.x)), 0, frameSize.width - 1);
                const int y = std::clamp(static_cast<int>(std::lround(k.y)), 0, frameSize.height - 1);
                if (labels.empty() || labels.at<std::uint16_t>(y, x) == 0) continue;
            }
            ++inRoi;
            float dProx = 0.0f;
            if (hasDepth) {
                const int j = e.flows[cu].correspondenceOf.empty() ? -1 : e.flows[cu].correspondenceOf[i];
                if (j < 0 || e.depth->status[static_cast<std::size_t>(j)] != FlowStatus::Kept) continue;
                dProx = static_cast<float>(e.depth->proximityAfterAhc[static_cast<std::size_t>(j)]);
            }
            rows.push_back(static_cast<int>(i));
            matrix.keypoints.push_back({k.x, k.y, dProx, k.scale, k.response, k.orientation,
                                        static_cast<std::int8_t>(k.laplacian >= 0 ? 1 : -1)});
        }
        if (!rows.empty()) {
            matrix.descriptors.create(static_cast<int>(rows.size()), 64, CV_32F);
            for (std::size_t r = 0; r < rows.size(); ++r)
                k1.descriptors.row(rows[r]).copyTo(matrix.descriptors.row(static_cast<int>(r)));
        }
        e.keypointCounts[cu] = {static_cast<int>(k1.keypoints.size()), inRoi,
                                static_cast<int>(matrix.keypoints.size())};
    }
    timer.lap("scene_matrix");
    if (cell.keypointCount() == 0) e.warnings.push_back("the Scene cell has no keypoints");
    cell.warnings = e.warnings;
    return e;
}

}  // namespace srs
