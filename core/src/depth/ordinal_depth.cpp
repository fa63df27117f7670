#include "srs/depth/ordinal_depth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "srs/depth/half_sample_mode.hpp"
#include "srs/depth/hierarchical_clustering.hpp"
#include "srs/depth/proximity_map.hpp"
#include "srs/error.hpp"

namespace srs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireParameter(bool ok, const char* key, const char* rule) {
    if (!ok)
        throwBadInput(std::string("ordinal depth: parameter depth.") + key + " " + rule);
}

void checkParameters(const DepthParameters& p) {
    requireParameter(std::isfinite(p.focalLengthPx) && p.focalLengthPx > 0, "focal_length_px",
                     "must be positive and finite");
    requireParameter(std::isfinite(p.omegaY), "omega_y", "must be finite");
    requireParameter(std::isfinite(p.zMax) && p.zMax >= 1, "z_max", "must be at least 1");
    requireParameter(std::isfinite(p.maxFlowFraction) && p.maxFlowFraction > 0, "max_flow_fraction",
                     "must be positive and finite");
    requireParameter(std::isfinite(p.minFlowPx) && p.minFlowPx >= 0, "min_flow_px",
                     "must be non-negative and finite");
    requireParameter(
        std::isfinite(p.clusterFraction) && p.clusterFraction > 0 && p.clusterFraction <= 1,
        "cluster_fraction", "must lie in (0, 1]");
    requireParameter(std::isfinite(p.proximitySigmaFraction) && p.proximitySigmaFraction > 0,
                     "proximity_sigma_fraction", "must be positive and finite");
    requireParameter(std::isfinite(p.proximitySupportSigmas) && p.proximitySupportSigmas > 0,
                     "proximity_support_sigmas", "must be positive and finite");
    const int linkage = static_cast<int>(p.linkage);
    requireParameter(linkage >= 0 && linkage <= 2, "linkage", "must be single, average or ward");
}

double median(std::vector<double> values) {
    if (values.empty())
        return 0;
    const std::size_t middle = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + middle, values.end());
    double upper = values[middle];
    if (values.size() % 2 == 1)
        return upper;
    const double lower = *std::max_element(values.begin(), values.begin() + middle);
    return 0.5 * (lower + upper);
}

std::string count(std::size_t part, std::size_t whole) {
    return std::to_string(part) + " of " + std::to_string(whole);
}

}  // namespace

std::string_view toString(FlowStatus status) {
    switch (status) {
        case FlowStatus::Kept:
            return "kept";
        case FlowStatus::InvalidCoordinates:
            return "invalid coordinates";
        case FlowStatus::FlowAboveMaximum:
            return "flow above the expected maximum";
        case FlowStatus::WrongDirection:
            return "moves against the camera motion";
        case FlowStatus::NoDisplacement:
            return "no horizontal displacement";
        case FlowStatus::BeyondZMax:
            return "depth beyond Z_max";
    }
    return "unknown";
}

OrdinalDepthResult estimateOrdinalDepth(std::span<const FlowCorrespondence> correspondences,
                                        cv::Size frameSize, const DepthParameters& parameters) {
    if (frameSize.width <= 0 || frameSize.height <= 0)
        throwBadInput("ordinal depth: empty frame size " + std::to_string(frameSize.width) + "x" +
                      std::to_string(frameSize.height));
    checkParameters(parameters);

    const std::size_t n = correspondences.size();
    const double f = parameters.focalLengthPx;
    OrdinalDepthResult r;
    r.motion = parameters.cameraMovesRight;
    std::size_t towardsRight = 0, towardsLeft = 0, finiteFlows = 0;
    if (r.motion == SidewaysMotion::Auto) {
        // u = x1 - x2 > 0 for a camera moving right (eq 5.4): the moving flows vote,
        // if most flows move at all (else there is no sideways motion to read).
        for (const FlowCorrespondence& c : correspondences) {
            const double parallax = static_cast<double>(c.x1) - c.x2 - parameters.omegaY * f;
            if (!std::isfinite(parallax))
                continue;
            ++finiteFlows;
            if (std::abs(parallax) <= parameters.minFlowPx)
                continue;
            ++(parallax > 0 ? towardsRight : towardsLeft);
        }
        // a pair moved up or down (or rotated about the optical axis) is not a
        // sideways pair: its horizontal flow orders nothing
        std::vector<double> us, vs;
        for (const FlowCorrespondence& c : correspondences) {
            const double u = static_cast<double>(c.x1) - c.x2, v = static_cast<double>(c.y1) - c.y2;
            if (std::isfinite(u) && std::isfinite(v)) {
                us.push_back(std::abs(u));
                vs.push_back(std::abs(v));
            }
        }
        if (!us.empty()) {
            const double medianU = median(us), medianV = median(vs);
            r.verticalMotion = medianV > medianU && medianV > parameters.minFlowPx;
        }
        const std::size_t moving =
            !r.verticalMotion && 2 * (towardsRight + towardsLeft) > finiteFlows
                ? towardsRight + towardsLeft
                : 0;
        const double needed = parameters.directionAgreement * static_cast<double>(moving);
        if (moving > 0 && static_cast<double>(towardsRight) >= needed && towardsRight > towardsLeft)
            r.motion = SidewaysMotion::Right;
        else if (moving > 0 && static_cast<double>(towardsLeft) >= needed &&
                 towardsLeft > towardsRight)
            r.motion = SidewaysMotion::Left;
    }
    const bool ambiguous = r.motion == SidewaysMotion::Auto;
    const double motionSign = r.motion == SidewaysMotion::Left ? -1.0 : 1.0;
    r.frameSize = frameSize;
    r.maxFlowPx = parameters.maxFlowFraction * frameSize.width;
    r.flows.resize(n);
    r.parallax.assign(n, kNaN);
    r.status.assign(n, FlowStatus::Kept);
    r.depth.assign(n, kNaN);
    r.normalisedDepth.assign(n, kNaN);
    r.proximity.assign(n, kNaN);
    r.proximityAfterAhc.assign(n, kNaN);
    r.clusterLabels.assign(n, -1);

    // Flow (eq 5.4) and the depth-bearing horizontal parallax. App. B with the
    // flow of eq 5.4 (u = x1 - x2, the negated image velocity of B.1) gives
    // Z / U = f / (u - ω_y f); a camera moving left (U < 0) flips the sign.
    std::vector<double> absU, absV;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const FlowCorrespondence& c = correspondences[i];
        const double u = static_cast<double>(c.x1) - c.x2;
        const double v = static_cast<double>(c.y1) - c.y2;
        r.flows[i] = cv::Point2f(static_cast<float>(u), static_cast<float>(v));
        const bool finite = std::isfinite(c.x1) && std::isfinite(c.y1) && std::isfinite(c.x2) &&
                            std::isfinite(c.y2);
        const bool inside = finite && c.x1 >= -0.5f && c.y1 >= -0.5f &&
                            c.x1 < frameSize.width - 0.5f && c.y1 < frameSize.height - 0.5f;
        if (!inside) {
            r.status[i] = FlowStatus::InvalidCoordinates;
            continue;
        }
        absU.push_back(std::abs(u));
        absV.push_back(std::abs(v));
        const double parallax = motionSign * (u - parameters.omegaY * f);
        r.parallax[i] = parallax;
        // Two branches give NoDisplacement, for two reasons.
        if (ambiguous) {                               // NOLINT(bugprone-branch-clone)
            r.status[i] = FlowStatus::NoDisplacement;  // no direction, no depth
        } else if (std::hypot(u, v) > r.maxFlowPx) {
            r.status[i] = FlowStatus::FlowAboveMaximum;
        } else if (parallax < -parameters.minFlowPx) {
            r.status[i] = FlowStatus::WrongDirection;
        } else if (parallax <= parameters.minFlowPx ||
                   parallax <=
                       0) {  // NOLINT(bugprone-branch-clone): another reason, the same status
            r.status[i] = FlowStatus::NoDisplacement;
        } else {
            r.depth[i] = f / parallax;  // Z_ord, eq 5.5 (in units of the baseline U)
            nearest = std::min(nearest, r.depth[i]);
        }
    }

    // Normalisation to [1, Z_max] by the nearest depth; d_prox (eq 5.6).
    for (std::size_t i = 0; i < n; ++i) {
        if (r.status[i] != FlowStatus::Kept)
            continue;
        const double normalised = r.depth[i] / nearest;
        if (normalised > parameters.zMax) {
            r.status[i] = FlowStatus::BeyondZMax;
            continue;
        }
        r.normalisedDepth[i] = normalised;
        r.proximity[i] = 1.0 / normalised;
        r.kept.push_back(i);
    }
    r.nearestDepth = r.kept.empty() ? 0.0 : nearest;
    for (std::size_t i = 0; i < n; ++i)
        if (r.status[i] != FlowStatus::Kept)
            r.dropped.push_back({i, r.status[i]});

    // Warnings about the pair as a whole.
    std::size_t tally[6] = {0, 0, 0, 0, 0, 0};
    for (FlowStatus s : r.status)
        ++tally[static_cast<int>(s)];
    const std::size_t invalid = tally[static_cast<int>(FlowStatus::InvalidCoordinates)];
    const std::size_t above = tally[static_cast<int>(FlowStatus::FlowAboveMaximum)];
    const std::size_t wrong = tally[static_cast<int>(FlowStatus::WrongDirection)];
    const std::size_t still = tally[static_cast<int>(FlowStatus::NoDisplacement)];
    std::size_t stillFlows =
        0;  // without a direction every flow is NoDisplacement; these truly are
    for (std::size_t i = 0; i < n; ++i)
        if (r.status[i] != FlowStatus::InvalidCoordinates &&
            std::abs(r.parallax[i]) <= parameters.minFlowPx)
            ++stillFlows;
    const std::size_t forward = r.kept.size() + tally[static_cast<int>(FlowStatus::BeyondZMax)];
    const std::size_t valid = n - invalid;
    if (n == 0)
        r.warnings.push_back("no correspondences: no depth");
    if (ambiguous && n > 0 && !r.verticalMotion)
        r.warnings.push_back("the sideways direction cannot be told from the flows (" +
                             std::to_string(towardsRight) + " point right, " +
                             std::to_string(towardsLeft) + " left, of " + std::to_string(n) +
                             "; a majority must move and depth.direction_agreement = " +
                             std::to_string(parameters.directionAgreement) +
                             " of those one way): no depth");
    else if (parameters.cameraMovesRight == SidewaysMotion::Auto &&
             r.motion == SidewaysMotion::Left)
        r.warnings.push_back("frames in the other order: the flows say the camera moved left (" +
                             std::to_string(towardsLeft) + " of " +
                             std::to_string(towardsRight + towardsLeft) +
                             " moving flows), so frame 2 is taken as left of frame 1");
    if (invalid > 0)
        r.warnings.push_back(count(invalid, n) +
                             " correspondences have non-finite coordinates or lie outside the "
                             "frame: dropped");
    if (valid > 0 && 2 * (ambiguous ? stillFlows : still) > valid)
        r.warnings.push_back("no horizontal displacement for " + count(still, valid) +
                             " correspondences: identical frames, or no sideways camera motion?");
    if (wrong > 0 && wrong > forward && 2 * wrong > valid - still)
        r.warnings.push_back("most flows point the other way (" + count(wrong, valid) +
                             "): frames swapped, or depth.camera_moves_right wrong?");
    if (valid > 0) {
        const double medianU = median(absU), medianV = median(absV);
        if (medianV > medianU && medianV > parameters.minFlowPx) {
            std::ostringstream text;
            text.precision(3);
            text << "vertical motion dominates (median |v| " << medianV << " px > median |u| "
                 << medianU << " px): the camera moved vertically or rotated? "
                 << (r.verticalMotion ? "not a sideways pair: no depth"
                                      : "the ordinal depth uses the horizontal flow only");
            r.warnings.push_back(text.str());
        }
    }
    if (valid > 0 && 4 * above > valid)
        r.warnings.push_back(count(above, valid) + " flows are longer than the expected maximum (" +
                             std::to_string(r.maxFlowPx) + " px): raise depth.max_flow_fraction?");
    if (n > 0 && r.kept.empty())
        r.warnings.push_back("no usable flow: no depth; D̂_prox is 1 everywhere (no weighting)");

    // AHC of the d_prox values (sec 5.2.3); each keeps its layer's mode.
    if (!r.kept.empty()) {
        std::vector<double> values;
        values.reserve(r.kept.size());
        for (std::size_t i : r.kept)
            values.push_back(r.proximity[i]);
        const long requested = std::lround(parameters.clusterFraction * values.size());
        r.clusterCount =
            static_cast<int>(std::clamp<long>(requested, 1, static_cast<long>(values.size())));
        const Clustering1d clustering =
            clusterHierarchically1d(values, r.clusterCount, parameters.linkage);
        r.clusterSizes = clustering.sizes;
        std::vector<std::vector<double>> members(r.clusterCount);
        for (std::size_t j = 0; j < values.size(); ++j)
            members[clustering.labels[j]].push_back(values[j]);
        for (const auto& layer : members)
            r.clusterValues.push_back(halfSampleMode(layer));
        for (std::size_t j = 0; j < values.size(); ++j) {
            r.clusterLabels[r.kept[j]] = clustering.labels[j];
            r.proximityAfterAhc[r.kept[j]] = r.clusterValues[clustering.labels[j]];
        }
    }

    // D_prox and D̂_prox (eq 5.7).
    std::vector<ProximitySample> samples;
    samples.reserve(r.kept.size());
    for (std::size_t i : r.kept)
        samples.push_back(
            {correspondences[i].x1, correspondences[i].y1,
             parameters.proximityMapsAfterAhc ? r.proximityAfterAhc[i] : r.proximity[i]});
    r.sparseProximity = sparseProximityMap(samples, frameSize);
    r.denseProximity = denseProximityMap(samples, frameSize, parameters.proximitySigmaFraction,
                                         parameters.proximitySupportSigmas);
    return r;
}

}  // namespace srs
