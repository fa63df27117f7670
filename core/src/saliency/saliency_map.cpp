#include "srs/saliency/saliency_map.hpp"

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"
#include "srs/saliency/entropy.hpp"
#include "srs/saliency/pyramid.hpp"
#include "srs/stage_timer.hpp"

namespace srs {

namespace {

void validate(const SaliencyParameters& p) {
    if (p.centreMin < 1 || p.centreMin > p.centreMax || p.deltaMin < 1 || p.deltaMin > p.deltaMax ||
        p.centreMax + p.deltaMax > p.pyramidScales) {
        throwBadInput("saliency: centre/surround scales (centre " + std::to_string(p.centreMin) +
                      ".." + std::to_string(p.centreMax) + ", delta " + std::to_string(p.deltaMin) +
                      ".." + std::to_string(p.deltaMax) + ") do not fit in pyramid_scales " +
                      std::to_string(p.pyramidScales));
    }
    if (p.mapScale < 1 || p.mapScale > p.pyramidScales) {
        throwBadInput("saliency: map_scale must lie in [1, pyramid_scales]");
    }
    if ((p.workingWidth >> (p.pyramidScales - 1)) < 1 ||
        (p.workingHeight >> (p.pyramidScales - 1)) < 1) {
        throwBadInput("saliency: working size " + std::to_string(p.workingWidth) + "x" +
                      std::to_string(p.workingHeight) + " is too small for " +
                      std::to_string(p.pyramidScales) + " pyramid scales");
    }
}

cv::Mat toBgr8(const cv::Mat& image) {
    if (image.empty())
        throwBadInput("saliency: the input frame is empty");
    if (image.depth() != CV_8U) {
        throwBadInput("saliency: the input frame must have 8-bit channels (got depth " +
                      std::to_string(image.depth()) + ")");
    }
    cv::Mat bgr;
    switch (image.channels()) {
        case 1:
            cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
            break;
        case 3:
            bgr = image;
            break;
        case 4:
            cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
            break;
        default:
            throwBadInput("saliency: the input frame must have 1, 3 or 4 channels (got " +
                          std::to_string(image.channels()) + ")");
    }
    return bgr;
}

void checkProximity(const cv::Mat& proximity) {
    if (!proximity.empty() && proximity.channels() != 1) {
        throwBadInput("saliency: the proximity map must have one channel (got " +
                      std::to_string(proximity.channels()) + ")");
    }
}

cv::Mat resizeTo(const cv::Mat& m, cv::Size size, int upInterpolation = cv::INTER_LINEAR) {
    if (m.size() == size)
        return m;
    cv::Mat out;
    const bool down = size.width < m.cols && size.height < m.rows;
    cv::resize(m, out, size, 0, 0, down ? cv::INTER_AREA : upInterpolation);
    return out;
}

cv::Mat normalisedToUnit(const cv::Mat& m) {
    cv::Mat out;
    cv::max(m, 0.0, out);
    double hi = 0.0;
    cv::minMaxLoc(out, nullptr, &hi);
    if (hi > 0.0)
        out /= hi;
    return out;
}

ConspicuityFeature buildFeature(std::string key, cv::Mat composite,
                                const std::vector<std::pair<std::string, cv::Mat>>& channels,
                                const SaliencyParameters& p, cv::Size mapSize, StageTimer& timer) {
    ConspicuityFeature f;
    f.key = std::move(key);
    f.composite = std::move(composite);
    for (const auto& [name, level1] : channels) {
        f.channels.push_back({name, gaussianPyramid(level1, p.pyramidScales)});
    }
    timer.lap("pyramids");
    cv::Mat sum = cv::Mat::zeros(mapSize, CV_32F);
    cv::Mat surround, contrast, normalised;  // scratch, reused across maps of one size
    for (int c = p.centreMin; c <= p.centreMax; ++c) {
        for (int d = p.deltaMin; d <= p.deltaMax; ++d) {
            DifferenceMap diff;
            diff.centre = c;
            diff.surround = c + d;
            const cv::Size centreSize =
                f.channels.front().pyramid[static_cast<size_t>(c - 1)].size();
            diff.map = cv::Mat::zeros(centreSize, CV_32F);
            for (const FeatureChannel& ch : f.channels) {
                const cv::Mat& centre = ch.pyramid[static_cast<size_t>(c - 1)];
                cv::resize(ch.pyramid[static_cast<size_t>(c + d - 1)], surround, centreSize, 0, 0,
                           cv::INTER_LINEAR);
                cv::absdiff(centre, surround, contrast);  // ‖P_c - P_s‖ (eq 4.2)
                N1Stats stats;
                normaliseN1Into(contrast, normalised, p.n1Max, p.n1LocalMaxThreshold, &stats);
                diff.map += normalised;
                diff.n1.push_back(stats);
            }
            sum += resizeTo(diff.map, mapSize);
            f.differences.push_back(std::move(diff));
        }
    }
    timer.lap("differences");
    f.conspicuity = normaliseN1(sum, p.n1Max, p.n1LocalMaxThreshold, &f.conspicuityN1);  // eq 4.3
    timer.lap("conspicuity");
    return f;
}

}  // namespace

const ConspicuityFeature& SaliencyResult::feature(std::string_view key) const {
    for (const auto& f : features) {
        if (f.key == key)
            return f;
    }
    throw Error(ErrorKind::Internal, "saliency: no composite feature \"" + std::string(key) + "\"");
}

SaliencyResult computeSaliency(const cv::Mat& image, const SaliencyParameters& p,
                               const cv::Mat& proximity) {
    checkProximity(proximity);
    SaliencyResult r = computeSaliencyMap(image, p);
    weightByProximity(r, proximity, p);
    return r;
}

SaliencyResult computeSaliencyMap(const cv::Mat& image, const SaliencyParameters& p) {
    validate(p);
    const cv::Mat bgr = toBgr8(image);
    SaliencyResult r;
    StageTimer timer(r.timingMs);
    r.frameSize = bgr.size();
    r.workingSize = cv::Size(p.workingWidth, p.workingHeight);
    r.workingBgr = resizeTo(bgr, r.workingSize);
    timer.lap("resize");

    const cv::Mat intensity = intensityFeature(r.workingBgr);
    timer.lap("feature_int");
    r.colour = opponentColourFeature(r.workingBgr, intensity, p.colourIntensityThreshold);
    timer.lap("feature_col");
    r.orientation = orientationFeature(intensity, p);
    timer.lap("feature_ort");
    r.edges = longEdgeFeature(intensity, p);
    timer.lap("feature_edge");
    if (p.skylineEnabled) {
        r.skyline = detectSkyline(r.workingBgr, intensity, r.edges.canny, p);
    } else {
        r.skyline.reason = "skyline disabled";
        r.skyline.composite = cv::Mat::zeros(r.workingSize, CV_32F);
    }
    timer.lap("feature_sky");

    cv::Size mapSize = r.workingSize;
    for (int k = 1; k < p.mapScale; ++k) {
        mapSize = cv::Size((mapSize.width + 1) / 2, (mapSize.height + 1) / 2);
    }
    r.mapSize = mapSize;
    const auto& o = r.orientation.responses;
    r.features.push_back(buildFeature("int", intensity, {{"int", intensity}}, p, mapSize, timer));
    r.features.push_back(buildFeature(
        "ort", r.orientation.composite,
        {{"ort0", o[0]}, {"ort45", o[1]}, {"ort90", o[2]}, {"ort135", o[3]}}, p, mapSize, timer));
    r.features.push_back(buildFeature("col", r.colour.composite,
                                      {{"rg", r.colour.redGreen}, {"by", r.colour.blueYellow}}, p,
                                      mapSize, timer));
    r.features.push_back(
        buildFeature("edge", r.edges.composite, {{"edge", r.edges.composite}}, p, mapSize, timer));
    r.features.push_back(buildFeature("sky", r.skyline.composite, {{"sky", r.skyline.composite}}, p,
                                      mapSize, timer));

    // eq 4.4: S_m = N2(Σ_j H(C^j) C^j). N1's output lies in [0, M_g^3]: the histogram range.
    r.weightedSum = cv::Mat::zeros(mapSize, CV_32F);
    const double range = p.n1Max * p.n1Max * p.n1Max;
    for (auto& f : r.features) {
        f.entropy = histogramEntropy(f.conspicuity, range, p.entropyBins);
        r.weightedSum += f.entropy * f.conspicuity;
    }
    timer.lap("entropy");
    N2Settings n2;
    n2.iterations = p.n2Iterations;
    n2.inputMax = p.n2InputMax;
    n2.excitationSigma = p.n2ExcitationSigma;
    n2.inhibitionSigma = p.n2InhibitionSigma;
    n2.excitation = p.n2Excitation;
    n2.inhibition = p.n2Inhibition;
    n2.globalInhibition = p.n2GlobalInhibition;
    r.saliencyRaw = normaliseN2(r.weightedSum, n2);
    timer.lap("n2");
    r.saliency = normalisedToUnit(resizeTo(r.saliencyRaw, r.workingSize, cv::INTER_CUBIC));
    r.saliencyFrame = normalisedToUnit(resizeTo(r.saliency, r.frameSize));
    timer.lap("resize_out");
    r.depthWeighted = r.saliency;  // S_dm = S_m until weighted, sharing its data
    r.depthWeightedFrame = r.saliencyFrame;
    return r;
}

void weightByProximity(SaliencyResult& r, const cv::Mat& proximity, const SaliencyParameters& p) {
    checkProximity(proximity);
    StageTimer timer(r.timingMs);
    // eq 4.5: S_dm = D̂_prox x S_m.
    if (!proximity.empty() && p.depthWeighting) {
        cv::Mat prox;
        proximity.convertTo(prox, CV_32F);
        if (cv::countNonZero(prox != prox) > 0) {
            throwBadInput("saliency: the proximity map holds NaN values");
        }
        r.proximity = resizeTo(prox, r.workingSize);
        cv::max(r.proximity, 0.0, r.proximity);
        double hi = 0.0;
        cv::minMaxLoc(r.proximity, nullptr, &hi);
        if (!(hi > 0.0))
            throwBadInput("saliency: the proximity map has no positive value");
        r.proximity /= hi;
        r.depthWeighted = normalisedToUnit(r.proximity.mul(r.saliency));
        r.depthWeightedFrame = normalisedToUnit(resizeTo(r.depthWeighted, r.frameSize));
    } else {
        r.proximity = cv::Mat();
        r.depthWeighted = r.saliency;  // S_dm = S_m, sharing its data
        r.depthWeightedFrame = r.saliencyFrame;
    }
    timer.lap("depth");
}

}  // namespace srs
