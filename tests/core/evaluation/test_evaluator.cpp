// The evaluation on a generated data set: sideways pairs cropped from
// synthetic "worlds"; positives are further along the same rail, the
// negative comes from another world. Checks eq 7.1/7.2 against the per-scene
// outcomes, determinism, and bad input.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <atomic>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "../../support/synthetic_world.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/evaluator.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace fs = std::filesystem;

namespace {

cv::Mat world(std::uint64_t seed) {
    return srs::testing::syntheticWorld(seed, 900, 300, 90);
}

class Dataset {
  public:
    Dataset() : dir_(fs::temp_directory_path() / ("srs-eval-" + std::to_string(::getpid()))) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const cv::Mat a = world(1), b = world(2), c = world(3);
        auto pair = [&](const cv::Mat& w, int x, const std::string& name) {
            cv::imwrite((dir_ / (name + "_1.png")).string(), w(cv::Rect(x, 30, 320, 240)));
            cv::imwrite((dir_ / (name + "_2.png")).string(),
                        w(cv::Rect(x + 6, 30, 320, 240)));  // camera moved right
        };
        pair(a, 40, "refA");
        pair(b, 40, "refB");
        pair(a, 70, "posA");
        pair(b, 60, "posB");
        pair(c, 300, "neg");
    }
    ~Dataset() { fs::remove_all(dir_); }
    fs::path manifest(const std::string& extra = "") const {
        const auto p = dir_ / "manifest.json";
        std::ofstream(p) << R"({"name": "generated", "kind": "recognition",
          "references": [{"id": "A", "frames": ["refA_1.png", "refA_2.png"]}, {"id": "B", "frames": ["refB_1.png", "refB_2.png"]}],
          "tests": [{"id": "pA", "frames": ["posA_1.png", "posA_2.png"], "expect": "A"},
                    {"id": "pB", "frames": ["posB_1.png", "posB_2.png"], "expect": "B"},
                    {"id": "n", "frames": ["neg_1.png", "neg_2.png"], "expect": null})"
                         << extra << "]}";
        return p;
    }
    fs::path file(const std::string& name) const { return dir_ / name; }

  private:
    fs::path dir_;
};

}  // namespace

TEST(Evaluator, RatesFollowEquations71And72FromTheOutcomes) {
    Dataset data;
    srs::EvaluationOptions options;
    options.variants = srs::variantsFromList("srs,simp5,dis_z,bow");
    options.iterations = 3;
    const auto result = srs::evaluateRecognition(srs::readRecognitionManifest(data.manifest()),
                                                 srs::Parameters{}, options);
    ASSERT_EQ(result.variants.size(), 4u);
    for (const auto& v : result.variants) {
        EXPECT_EQ(v.nPos, 2);
        EXPECT_EQ(v.nNeg, 1);
        ASSERT_EQ(v.scenes.size(), 3u);
        double pos = 0, neg = 0;
        for (const auto& s : v.scenes) {
            EXPECT_LE(s.correct, 3);
            (s.positive ? pos : neg) += s.correct;
            if (!s.positive) {
                EXPECT_EQ(s.correct, 3 - s.accepted);  // a negative is right iff rejected
            }
        }
        EXPECT_DOUBLE_EQ(v.pAcc, 100.0 * pos / (2 * 3));
        EXPECT_DOUBLE_EQ(v.pRej, 100.0 * neg / (1 * 3));
        EXPECT_DOUBLE_EQ(v.pOverall, (v.pAcc * 2 + v.pRej * 1) / 3);
        EXPECT_GE(v.pr.averagePrecision, 0.0);
        EXPECT_LE(v.pr.averagePrecision, 1.0);
    }
    EXPECT_GT(result.encodeMsMedian, 0.0);
    // the JSON has the documented keys
    const auto j = nlohmann::json::parse(srs::evaluationToJson(result));
    for (const char* k :
         {"P_acc", "P_rej", "P_overall", "N_pos", "N_neg", "auc", "recall_at_100_precision"})
        EXPECT_TRUE(j["variants"]["srs"].contains(k)) << k;
    EXPECT_TRUE(j["timing"].contains("encode_ms_median"));
    EXPECT_TRUE(j["timing"].contains("query_ms_per_reference_median"));
    EXPECT_TRUE(j["parameters"].contains("decision"));
    EXPECT_NE(srs::evaluationToMarkdown(result).find("| srs |"), std::string::npos);
}

TEST(Evaluator, SameSeedsSameOutcomesAnyThreadCount) {
    Dataset data;
    const auto manifest = srs::readRecognitionManifest(data.manifest());
    srs::EvaluationOptions options;
    options.iterations = 2;
    options.threads = 1;
    const auto a = srs::evaluateRecognition(manifest, srs::Parameters{}, options);
    options.threads = 2;
    const auto b = srs::evaluateRecognition(manifest, srs::Parameters{}, options);
    ASSERT_EQ(a.variants[0].scenes.size(), b.variants[0].scenes.size());
    for (std::size_t i = 0; i < a.variants[0].scenes.size(); ++i) {
        EXPECT_EQ(a.variants[0].scenes[i].accepted, b.variants[0].scenes[i].accepted);
        EXPECT_EQ(a.variants[0].scenes[i].matched, b.variants[0].scenes[i].matched);
        EXPECT_EQ(a.variants[0].scenes[i].gCandMedian, b.variants[0].scenes[i].gCandMedian);
    }
}

TEST(Evaluator, FramesOfDifferentSizesNameTheScene) {
    Dataset data;
    cv::imwrite(data.file("small.png").string(), cv::Mat(50, 50, CV_8UC3, cv::Scalar(1, 2, 3)));
    const auto manifest = srs::readRecognitionManifest(
        data.manifest(R"(, {"id": "odd", "frames": ["posA_1.png", "small.png"], "expect": null})"));
    srs::EvaluationOptions options;
    options.iterations = 1;
    try {
        (void)srs::evaluateRecognition(manifest, srs::Parameters{}, options);
        FAIL() << "no error";
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("\"odd\""), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("different sizes"), std::string::npos) << e.what();
    }
}

// A stop request (srs evaluate --max-minutes) ends the evaluation in the stage it
// comes in, naming the stage and how far it got, and gives no result.
TEST(Evaluator, AStopRequestEndsTheStageItComesIn) {
    Dataset data;
    const auto manifest = srs::readRecognitionManifest(data.manifest());
    const std::size_t scenes = manifest.references.size() + manifest.tests.size();
    srs::EvaluationOptions options;
    options.iterations = 2;
    options.threads = 1;
    std::atomic<std::size_t> asked{0};
    const auto stopAfter = [&](std::size_t n) {
        asked = 0;
        options.stopRequested = [&asked, n] { return ++asked > n; };
    };
    const auto message = [&] {
        try {
            (void)srs::evaluateRecognition(manifest, srs::Parameters{}, options);
        } catch (const srs::Error& e) {
            EXPECT_EQ(e.kind(), srs::ErrorKind::BadInput);
            return std::string(e.what());
        }
        return std::string("no error");
    };
    stopAfter(0);  // at once: before the first scene is encoded
    EXPECT_EQ(message(), "the evaluation was stopped while encoding, after 0 of " +
                             std::to_string(scenes) + "; no result");
    stopAfter(2);  // one thread: two scenes encoded, then the stop
    EXPECT_EQ(message(), "the evaluation was stopped while encoding, after 2 of " +
                             std::to_string(scenes) + "; no result");
    // every scene encoded and one (test, run) matched: the stop comes in the matching
    stopAfter(scenes + 1);
    EXPECT_EQ(message(), "the evaluation was stopped while matching (srs), after 1 of " +
                             std::to_string(manifest.tests.size() * 2) + "; no result");
    // asked once per scene, (test, run) and decision, and never stopping: the full result
    stopAfter(1000000);
    EXPECT_EQ(srs::evaluateRecognition(manifest, srs::Parameters{}, options).variants.size(), 1U);
    EXPECT_EQ(asked.load(), scenes + 2 * 2 * manifest.tests.size());
}

// The evaluator matches each (test, run) once per encoding and decides every
// variant of that encoding from it. Reference: each variant queried on its
// own with queryScene, as a user would (its channel mask in the matching).
TEST(Evaluator, VariantsDecidedFromOneMatchingEqualTheirOwnQueries) {
    Dataset data;
    const auto manifest = srs::readRecognitionManifest(data.manifest());
    srs::EvaluationOptions options;
    options.variants = srs::variantsFromList("srs,dis_hue,en_sat,dis_z,simp10");
    options.iterations = 2;
    options.threads = 2;
    const auto result = srs::evaluateRecognition(manifest, srs::Parameters{}, options);

    srs::Parameters single;
    single.features.threads = 1;
    const auto encode = [&](const srs::ManifestScene& s) {
        return srs::encodeScene(srs::loadSceneCapture(s.frames[0], s.frames[1]), single).cell;
    };
    std::vector<srs::ReferenceScene> refs;
    for (const auto& r : manifest.references)
        refs.push_back({r.id, r.place, encode(r)});
    std::vector<srs::SceneCell> tests;
    for (const auto& t : manifest.tests)
        tests.push_back(encode(t));
    ASSERT_EQ(result.variants.size(), options.variants.size());
    int acceptedRuns = 0;
    for (std::size_t v = 0; v < options.variants.size(); ++v) {
        const auto& variant = options.variants[v];
        for (std::size_t t = 0; t < tests.size(); ++t) {
            int accepted = 0;
            std::map<std::string, int> matched;
            std::vector<double> scores;  // the candidate's score per run, as the evaluator keeps it
            for (int k = 0; k < options.iterations; ++k) {
                const auto q = srs::queryScene(tests[t], refs, srs::Parameters{}, variant,
                                               static_cast<std::uint64_t>(k), 1);
                accepted += q.trace.accepted() ? 1 : 0;
                if (const auto* m = q.trace.match())
                    ++matched[m->referenceId];
                if (q.trace.candidate)
                    scores.push_back(variant.rule == srs::DecisionRule::Simple
                                         ? q.trace.pi[*q.trace.candidate].nPercent
                                         : q.trace.gCand);
            }
            std::sort(scores.begin(), scores.end());
            const auto& outcome = result.variants[v].scenes[t];
            EXPECT_EQ(outcome.accepted, accepted) << variant.name << ", " << outcome.id;
            EXPECT_EQ(outcome.matched, matched) << variant.name << ", " << outcome.id;
            ASSERT_EQ(scores.size(), 2u) << "every run has a candidate";
            EXPECT_EQ(outcome.gCandMedian, 0.5 * (scores[0] + scores[1]))
                << variant.name << ", " << outcome.id;
            acceptedRuns += accepted;
        }
    }
    EXPECT_GT(acceptedRuns, 0);  // the comparison is not between empty decisions
}

// Issue 16: a test whose frames are swapped keeps its encoder's warning in the
// JSON (per scene and named at the top), and every rejected scene has a cause;
// issue 15: srs_dc and srs_cal run beside srs, with their calibration named.
TEST(Evaluator, WarningsAndCausesReachTheReport) {
    Dataset data;
    srs::EvaluationOptions options;
    options.variants = srs::variantsFromList("srs,srs_dc,srs_cal");
    options.iterations = 2;
    const auto manifest = srs::readRecognitionManifest(data.manifest(
        R"(, {"id": "swapped", "frames": ["posA_2.png", "posA_1.png"], "expect": "A"})"));
    const auto result = srs::evaluateRecognition(manifest, srs::Parameters{}, options);
    ASSERT_EQ(result.variants.size(), 3u);
    const auto& srsVariant = result.variants[0];
    const auto swapped = std::find_if(srsVariant.scenes.begin(), srsVariant.scenes.end(),
                                      [](const auto& s) { return s.id == "swapped"; });
    ASSERT_NE(swapped, srsVariant.scenes.end());
    EXPECT_TRUE(std::any_of(swapped->warnings.begin(), swapped->warnings.end(), [](const auto& w) {
        return w.find("frames in the other order") != std::string::npos;
    }));
    EXPECT_TRUE(std::any_of(result.warnings.begin(), result.warnings.end(), [](const auto& w) {
        return w.find("test \"swapped\"") != std::string::npos;
    }));
    for (const auto& v : result.variants)
        for (const auto& s : v.scenes)
            if (s.accepted == 0) {
                EXPECT_FALSE(s.cause.empty()) << v.name << " " << s.id;
            }
    EXPECT_TRUE(result.variants[0].notes.empty());  // the thesis's fixed floors
    ASSERT_FALSE(result.variants[1].notes.empty());
    EXPECT_NE(result.variants[1].notes[0].find("2 cross-place comparisons"), std::string::npos)
        << result.variants[1].notes[0];  // 2 references, 2 places: too few, fixed floors
    const auto j = nlohmann::json::parse(srs::evaluationToJson(result));
    EXPECT_TRUE(j["scenes"][0].contains("cause"));
    EXPECT_TRUE(j["scenes"][0].contains("warnings"));
    EXPECT_TRUE(j["variants"]["srs_dc"].contains("notes"));
}
