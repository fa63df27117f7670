// Parameters: the thesis defaults (SPEC §4), JSON round trip, and rejection of
// unknown keys and out-of-range values with a message naming the key and range.
#include <gtest/gtest.h>

#include <string>

#include "srs/error.hpp"
#include "srs/parameters.hpp"
#include "srs/variant.hpp"

namespace {
std::string errorOf(const std::string& json) {
    try {
        (void)srs::parametersFromJson(json, "p.json");
    } catch (const srs::Error& e) {
        EXPECT_EQ(e.kind(), srs::ErrorKind::BadInput);
        return e.what();
    }
    return {};
}
/// A committed parameters profile, resources/params/<name> (throws naming a missing file).
srs::Parameters profile(const char* name) {
    return srs::loadParameters(std::string(SRS_SOURCE_DIR "/resources/params/") + name);
}

}  // namespace

TEST(Parameters, ThesisDefaults) {
    const srs::Parameters p;
    EXPECT_EQ(p.saliency.workingWidth, 512);  // sec 4.4
    EXPECT_EQ(p.saliency.workingHeight, 384);
    EXPECT_EQ(p.saliency.pyramidScales, 8);  // eq 4.1
    EXPECT_EQ(p.saliency.centreMin, 2);      // c ∈ {2,3,4}, s = c + {3,4}
    EXPECT_EQ(p.saliency.centreMax, 4);
    EXPECT_EQ(p.saliency.deltaMin, 3);
    EXPECT_EQ(p.saliency.deltaMax, 4);
    EXPECT_DOUBLE_EQ(p.features.dRatio, 0.83);           // sec 5.1.3
    EXPECT_DOUBLE_EQ(p.features.ransacTolerance, 0.02);  // App. D console
    EXPECT_EQ(p.features.ransacMinPoints, 20);
    EXPECT_EQ(p.features.ransacPointsPerTrial, 10);
    EXPECT_EQ(p.features.ransacRuns, 5);
    EXPECT_DOUBLE_EQ(p.decision.tPercent, 10.0);  // sec 6.2.2
    EXPECT_EQ(p.decision.nTop, 5);
    EXPECT_DOUBLE_EQ(p.decision.tRankCap, 0.6);
    EXPECT_DOUBLE_EQ(p.decision.dMin, 0.01);           // sec 6.2.3
    EXPECT_DOUBLE_EQ(p.decision.dMinAmbiguous, 0.05);  // sec 6.2.4
    EXPECT_EQ(p.evaluation.iterations, 20);            // sec 7.2
    EXPECT_GE(p.depth.clusterFraction, 0.2);           // sec 5.2.3: 20-25 %
    EXPECT_LE(p.depth.clusterFraction, 0.25);
}

TEST(Parameters, JsonRoundTripKeepsEveryValue) {
    srs::Parameters p;
    p.decision.dMin = 0.025;
    p.decision.tRankRule = srs::TRankRule::MinOfFamilies;
    p.features.surfUpright = true;
    p.saliency.roiMax = 11;
    const auto again = srs::parametersFromJson(srs::toJson(p), "round-trip");
    EXPECT_EQ(srs::toJson(again), srs::toJson(p));
    EXPECT_DOUBLE_EQ(again.decision.dMin, 0.025);
    EXPECT_EQ(again.decision.tRankRule, srs::TRankRule::MinOfFamilies);
    EXPECT_TRUE(again.features.surfUpright);
    EXPECT_EQ(again.saliency.roiMax, 11);
}

TEST(Parameters, PartialJsonKeepsTheRest) {
    const auto p = srs::parametersFromJson(R"({"decision": {"d_min_ambiguous": 0.03}})", "p.json");
    EXPECT_DOUBLE_EQ(p.decision.dMinAmbiguous, 0.03);
    EXPECT_DOUBLE_EQ(p.decision.dMin, 0.01);
    EXPECT_EQ(p.decision.nTop, 5);
}

TEST(Parameters, RejectsUnknownKeysNamingThem) {
    const auto e = errorOf(R"({"decision": {"t_pct": 3}})");
    EXPECT_NE(e.find("p.json"), std::string::npos);
    EXPECT_NE(e.find("decision.t_pct"), std::string::npos);
    EXPECT_NE(e.find("t_percent"), std::string::npos);  // lists the known keys
    EXPECT_NE(errorOf(R"({"decisions": {}})").find("unknown group \"decisions\""),
              std::string::npos);
}

TEST(Parameters, RejectsOutOfRangeNamingTheRange) {
    const auto e = errorOf(R"({"decision": {"t_percent": 150}})");
    EXPECT_NE(e.find("decision.t_percent"), std::string::npos);
    EXPECT_NE(e.find("[0, 100]"), std::string::npos);
    EXPECT_NE(errorOf(R"({"decision": {"n_top": 0}})").find("decision.n_top"), std::string::npos);
    EXPECT_NE(errorOf(R"({"decision": {"n_top": 2.5}})").find("integer"), std::string::npos);
    EXPECT_NE(errorOf(R"({"features": {"surf_upright": 1}})").find("true or false"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"decision": {"t_rank_rule": "mean"}})").find("per_family"),
              std::string::npos);
    EXPECT_NE(errorOf("{not json").find("not valid JSON"), std::string::npos);
    EXPECT_NE(errorOf("[1, 2]").find("JSON object"), std::string::npos);
}

TEST(Parameters, RejectsInconsistentCombinations) {
    EXPECT_NE(errorOf(R"({"saliency": {"roi_min": 9, "roi_max": 4}})").find("roi_min"),
              std::string::npos);
}

TEST(Parameters, EncodingHashFollowsEncodingParametersOnly) {
    const srs::Parameters base;
    srs::Parameters decisionChanged = base;
    decisionChanged.decision.dMin = 0.03;
    decisionChanged.evaluation.iterations = 3;
    srs::Parameters threadsChanged = base;
    threadsChanged.features.threads = 1;
    srs::Parameters saliencyChanged = base;
    saliencyChanged.saliency.roiMax += 1;
    srs::Parameters featuresChanged = base;
    featuresChanged.features.surfHessianThreshold *= 2;
    EXPECT_EQ(srs::encodingHash(base), srs::encodingHash(decisionChanged));
    EXPECT_EQ(srs::encodingHash(base), srs::encodingHash(threadsChanged));
    EXPECT_NE(srs::encodingHash(base), srs::encodingHash(saliencyChanged));
    EXPECT_NE(srs::encodingHash(base), srs::encodingHash(featuresChanged));
    EXPECT_EQ(srs::encodingHashHex(base).size(), 16u);
}

TEST(Parameters, TheSimilarityVoteOffLeavesTheHashOfDatabasesMadeBeforeIt) {
    // 76360e51ec0f066e is the encoding hash that databases made with the default
    // parameters carried before features.consistency_* existed (srs db add with the build
    // of 3dce281, read back with sqlite3): at 0 the new fields must not change it.
    const srs::Parameters defaults;
    EXPECT_EQ(srs::encodingHashHex(defaults), "76360e51ec0f066e");
    srs::Parameters voting = defaults;
    voting.features.consistencyAngleBin = 30;
    EXPECT_NE(srs::encodingHash(voting), srs::encodingHash(defaults));
    srs::Parameters scaleOnly = defaults;
    scaleOnly.features.consistencyScaleBin = 1;
    EXPECT_NE(srs::encodingHash(scaleOnly), srs::encodingHash(defaults));
    EXPECT_NE(srs::encodingHash(scaleOnly), srs::encodingHash(voting));
    EXPECT_NE(
        errorOf(R"({"features": {"consistency_angle_bin": 0.5}})").find("consistency_angle_bin"),
        std::string::npos);
    EXPECT_NE(
        errorOf(R"({"features": {"consistency_scale_bin": 0.01}})").find("consistency_scale_bin"),
        std::string::npos);
}

TEST(Parameters, DescribeListsEveryGroup) {
    const auto text = srs::describeParameters();
    for (const char* key : {"saliency.working_width", "features.d_ratio", "depth.z_max",
                            "decision.d_min_ambiguous", "evaluation.iterations"})
        EXPECT_NE(text.find(key), std::string::npos) << key;
}

// Issue 19: RANSAC's work is capped so that a verification finishes in
// seconds; the limit names both keys and the product.
TEST(Parameters, RansacWorkIsCapped) {
    EXPECT_NO_THROW((void)srs::parametersFromJson(
        R"({"features": {"ransac_runs": 5, "ransac_max_trials": 20000}})", "p.json"));
    try {
        (void)srs::parametersFromJson(
            R"({"features": {"ransac_runs": 1000, "ransac_max_trials": 1000000}})", "p.json");
        FAIL() << "accepted 10^9 trials";
    } catch (const srs::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("ransac_runs"), std::string::npos) << m;
        EXPECT_NE(m.find("ransac_max_trials"), std::string::npos) << m;
        EXPECT_NE(m.find("1000000000"), std::string::npos) << m;
    }
}

// Saliency's passes over its working pixels are capped like RANSAC's trials: 24 passes at
// 4096 x 4096 are allowed (3.4-6 s a frame here, docs/reliability.md), 25 are not, and the
// thesis's 512 x 384 may take every N2 iteration and ROI pass their ranges allow (100 + 1000).
TEST(Parameters, SaliencyWorkIsCapped) {
    EXPECT_NO_THROW((void)srs::parametersFromJson(
        R"({"saliency": {"working_width": 4096, "working_height": 4096, "n2_iterations": 12,
                         "roi_max_iterations": 12}})",
        "p.json"));
    EXPECT_NO_THROW((void)srs::parametersFromJson(
        R"({"saliency": {"n2_iterations": 100, "roi_max_iterations": 1000}})", "p.json"));
    try {
        (void)srs::parametersFromJson(
            R"({"saliency": {"working_width": 4096, "working_height": 4096, "n2_iterations": 13,
                             "roi_max_iterations": 12}})",
            "p.json");
        FAIL() << "accepted 25 passes at 4096 x 4096";
    } catch (const srs::Error& e) {
        const std::string m = e.what();
        for (const char* part :
             {"n2_iterations", "roi_max_iterations", "4096 × 4096 × 25", "419430400", "402653184"})
            EXPECT_NE(m.find(part), std::string::npos) << part << " not in: " << m;
    }
}

// The SURF-flow profile (the depth of the thesis, and of srs before issue 20)
// differs from the defaults in exactly the flow source, the unreliable rows and the
// descriptors' storage (float32, as before issue 18).
TEST(Parameters, SurfDepthProfile) {
    const auto p = profile("surf_depth.json");
    EXPECT_EQ(p.depth.flowSource, srs::FlowSource::Surf);
    EXPECT_FALSE(p.depth.keepUnreliableWithoutDepth);
    EXPECT_EQ(p.features.descriptorStorage, srs::DescriptorStorage::Float32);
    srs::Parameters back = p;
    const srs::Parameters defaults;
    back.depth.flowSource = defaults.depth.flowSource;
    back.depth.keepUnreliableWithoutDepth = defaults.depth.keepUnreliableWithoutDepth;
    back.features.descriptorStorage = defaults.features.descriptorStorage;
    EXPECT_EQ(srs::encodingHash(back), srs::encodingHash(defaults));
    EXPECT_NE(srs::encodingHash(p), srs::encodingHash(defaults));
}

// The full-size dense-flow profile (docs/depth.md's figures with DIS medium's own
// settings) is the medium DIS preset's own steps, a backward flow as fine as the
// forward one, and the 0.5 px and 2 px tolerances; nothing else differs from the
// defaults.
TEST(Parameters, DenseFullDepthProfile) {
    const auto p = profile("dense_full_depth.json");
    EXPECT_EQ(p.depth.flowSource, srs::FlowSource::SurfAndDense);
    EXPECT_EQ(p.depth.denseFlowDescentIterations, -1);
    EXPECT_EQ(p.depth.denseFlowRefinementIterations, -1);
    EXPECT_EQ(p.depth.denseBackwardFinestScale, -2);  // as the forward flow
    EXPECT_EQ(p.depth.denseForwardBackwardPx, 0.5);
    EXPECT_EQ(p.depth.denseAgreementPx, 2.0);
    srs::Parameters back = p;
    const srs::Parameters defaults;
    back.depth.denseFlowDescentIterations = defaults.depth.denseFlowDescentIterations;
    back.depth.denseFlowRefinementIterations = defaults.depth.denseFlowRefinementIterations;
    back.depth.denseBackwardFinestScale = defaults.depth.denseBackwardFinestScale;
    back.depth.denseForwardBackwardPx = defaults.depth.denseForwardBackwardPx;
    back.depth.denseAgreementPx = defaults.depth.denseAgreementPx;
    EXPECT_EQ(srs::encodingHash(back), srs::encodingHash(defaults));
    EXPECT_NE(srs::encodingHash(p), srs::encodingHash(defaults));
}

// The thesis profile turns off everything this project does beyond the thesis by
// default: the dense flow, unknown-depth rows, the direction of motion found from the
// flows, float16 descriptors and the shortlist.
TEST(Parameters, ThesisProfile) {
    const auto p = profile("thesis.json");
    EXPECT_EQ(p.depth.flowSource, srs::FlowSource::Surf);
    EXPECT_FALSE(p.depth.keepUnreliableWithoutDepth);
    EXPECT_EQ(p.features.descriptorStorage, srs::DescriptorStorage::Float32);
    EXPECT_EQ(p.shortlist.k, 0);
    EXPECT_EQ(p.depth.cameraMovesRight, srs::SidewaysMotion::Right);
    // what the thesis fixes and srs leaves off by default stays off
    EXPECT_EQ(p.features.workingLongSide, 0);
    EXPECT_FALSE(p.decision.calibrated);
}

// The precise-depth profile shipped in resources/ parses, turns both
// additions on, and leaves the thesis defaults of everything else.
TEST(Parameters, PreciseDepthProfile) {
    const auto p = profile("precise_depth.json");
    const srs::Parameters defaults;
    EXPECT_EQ(defaults.depth.refineRadius, 0);  // off by default
    EXPECT_EQ(defaults.depth.consistencyNeighbours, 0);
    EXPECT_EQ(p.depth.refineRadius, 5);
    EXPECT_EQ(p.depth.refineIterations, 3);            // the 2-D sub-pixel alignment
    EXPECT_EQ(defaults.depth.refineIterations, 0);     // parabola only, as before it existed
    EXPECT_EQ(p.depth.refineRowNeighbours, 8);         // y2 from the neighbouring flows' v
    EXPECT_EQ(defaults.depth.refineRowNeighbours, 0);  // y2 from SURF
    EXPECT_EQ(p.depth.consistencyNeighbours, 8);
    EXPECT_EQ(p.depth.consistencySupport, 3);
    EXPECT_TRUE(p.depth.keepUnreliableWithoutDepth);         // keeps the keypoints for the decision
    EXPECT_TRUE(defaults.depth.keepUnreliableWithoutDepth);  // so do the defaults (issue 20)
    // the profile measures the SURF match, as the thesis does; the defaults read the dense flow
    EXPECT_EQ(p.depth.flowSource, srs::FlowSource::Surf);
    EXPECT_EQ(defaults.depth.flowSource, srs::FlowSource::SurfAndDense);
    EXPECT_EQ(p.features.dRatio, defaults.features.dRatio);
    EXPECT_EQ(p.decision.dMin, defaults.decision.dMin);
    EXPECT_NE(srs::encodingHash(p), srs::encodingHash(defaults));  // another encoding
    // support above the neighbours is refused, naming both keys
    try {
        (void)srs::parametersFromJson(
            R"({"depth": {"consistency_neighbours": 2, "consistency_support": 3}})", "p.json");
        FAIL() << "accepted";
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("consistency_support"), std::string::npos);
    }
}

// Issue 15: the real-photo profile in resources/ is srs_cal's overlay, each
// ablation is one part of it, and the defaults stay the thesis's (every part off).
TEST(Parameters, RealPhotoProfileIsTheOverlayOfSrsCal) {
    const auto file = profile("real_photos.json");
    const auto overlay =
        srs::parametersFromJson(srs::variantFromName("srs_cal").parametersOverlay, "srs_cal");
    EXPECT_EQ(srs::toJson(file), srs::toJson(overlay));
    EXPECT_EQ(file.features.workingLongSide, 640);
    EXPECT_GT(file.features.keypointBudgetMin, 0);
    EXPECT_TRUE(file.decision.calibrated);
    const srs::Parameters thesis;
    EXPECT_EQ(thesis.features.workingLongSide, 0);
    EXPECT_EQ(thesis.features.keypointBudgetMin, 0);
    EXPECT_EQ(thesis.features.keypointBudgetMax, 0);
    EXPECT_FALSE(thesis.decision.calibrated);
    const auto wr = srs::parametersFromJson(srs::variantFromName("srs_wr").parametersOverlay, "wr");
    EXPECT_EQ(wr.features.workingLongSide, 640);
    EXPECT_EQ(wr.features.keypointBudgetMin, 0);
    EXPECT_FALSE(wr.decision.calibrated);
    const auto kb = srs::parametersFromJson(srs::variantFromName("srs_kb").parametersOverlay, "kb");
    EXPECT_EQ(kb.features.workingLongSide, 0);
    EXPECT_EQ(kb.features.keypointBudgetMax, file.features.keypointBudgetMax);
    EXPECT_EQ(kb.features.surfMaxKeypoints, file.features.surfMaxKeypoints);
    EXPECT_EQ(file.features.surfMaxKeypoints, 1000);
    EXPECT_EQ(thesis.features.surfMaxKeypoints, 0);  // the thesis caps nothing
    const auto sv = srs::parametersFromJson(srs::variantFromName("srs_sv").parametersOverlay, "sv");
    EXPECT_EQ(sv.features.consistencyAngleBin, file.features.consistencyAngleBin);
    EXPECT_EQ(sv.features.ransacMinPoints, file.features.ransacMinPoints);
    EXPECT_EQ(sv.features.workingLongSide, 0);
    EXPECT_EQ(thesis.features.consistencyAngleBin, 0);
    EXPECT_EQ(thesis.features.consistencyScaleBin, 0);
    const auto dc = srs::parametersFromJson(srs::variantFromName("srs_dc").parametersOverlay, "dc");
    EXPECT_TRUE(dc.decision.calibrated);
    EXPECT_EQ(srs::encodingHash(dc), srs::encodingHash(thesis));  // the decision alone
    srs::Parameters bad;
    bad.features.keypointBudgetMin = 200;
    bad.features.keypointBudgetMax = 100;
    EXPECT_THROW(srs::validate(bad), srs::Error);
}

// encodingDifferences names the keys encodingHash reads, by hand: a key of the encoding
// (features.working_long_side, saliency.*), never the thread count or the decision.
TEST(Parameters, EncodingDifferencesNameOnlyTheEncodingsKeys) {
    const srs::Parameters thesis;
    EXPECT_TRUE(srs::encodingDifferences(thesis, thesis).empty());
    srs::Parameters other = thesis;
    other.features.threads = 3;        // never changes a result
    other.decision.calibrated = true;  // the decision, not the encoding
    other.shortlist.k = 7;
    EXPECT_TRUE(srs::encodingDifferences(thesis, other).empty());
    EXPECT_EQ(srs::encodingHash(thesis), srs::encodingHash(other));
    other.features.workingLongSide = 640;
    other.saliency.n2Iterations = thesis.saliency.n2Iterations + 1;
    const auto keys = srs::encodingDifferences(thesis, other);
    ASSERT_EQ(keys.size(), 2u);
    // in the listing's order: saliency comes before features
    EXPECT_EQ(keys[0], "saliency.n2_iterations " + std::to_string(thesis.saliency.n2Iterations) +
                           " -> " + std::to_string(other.saliency.n2Iterations));
    EXPECT_EQ(keys[1], "features.working_long_side 0 -> 640");
    EXPECT_NE(srs::encodingHash(thesis), srs::encodingHash(other));
}

// A key added after databases were made leaves, at its default, every stored encoding's hash
// as it was: the defaults' and the real-photo profile's hashes as srs 0.x wrote them before
// features.surf_cap_selection existed (`srs db list --json` / `srs db params` of databases
// made with them).
TEST(Parameters, NewKeysAtTheirDefaultKeepTheStoredHashes) {
    EXPECT_EQ(srs::encodingHashHex(srs::Parameters{}), "76360e51ec0f066e");
    const auto real = srs::loadParameters(SRS_SOURCE_DIR "/resources/params/real_photos.json");
    EXPECT_EQ(srs::encodingHashHex(real), "3f4c81589bd509cb");
    srs::Parameters covering;
    covering.features.surfCapSelection = srs::CapSelection::Covering;
    EXPECT_NE(srs::encodingHash(covering), srs::encodingHash(srs::Parameters{}));
}
