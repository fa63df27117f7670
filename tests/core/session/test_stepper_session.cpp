// The stepper's controllers (srs/session/stepper_session.hpp), Qt-free, on the
// Oxford graffiti photos: a reference graf1 and the tests graf3 (graf1's wall seen
// 30 degrees further round, so a positive) and box (another scene, a negative).
// The matcher's Π_s must be the one srs::queryScene computes for the same seed;
// cancel stops at a step, steps never go back, and the summary follows eq 7.1/7.2.
#include <gtest/gtest.h>

#include <filesystem>

#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/image/image_io.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/session/stepper_session.hpp"

namespace fs = std::filesystem;

namespace {

fs::path sample(const char* name) {
    return fs::path(SRS_OPENCV_SAMPLES) / name;
}

bool haveSamples() {
    return fs::exists(sample("graf1.png")) && fs::exists(sample("graf3.png")) &&
           fs::exists(sample("box.png"));
}

srs::RecognitionManifest manifest() {
    srs::RecognitionManifest m;
    m.name = "graf";
    m.references.push_back({"graf1", {sample("graf1.png")}, "wall", {}});
    m.tests.push_back({"graf3", {sample("graf3.png")}, "", {"graf1"}});
    m.tests.push_back({"box", {sample("box.png")}, "", {}});
    m.tests.push_back({"ghost", {"/nonexistent/ghost.png"}, "", {"graf1"}});
    return m;
}

srs::ReferenceScene graf1(const srs::Parameters& p) {
    return {"graf1", "wall", srs::encodeScene(srs::loadSceneCapture(sample("graf1.png")), p).cell};
}

}  // namespace

TEST(StepperSession, MatchesAsAQueryDoesAndJudgesAsTheEvaluator) {
    if (!haveSamples())
        GTEST_SKIP() << "opencv-doc samples are not installed";
    const srs::Parameters p;
    const auto m = manifest();
    const srs::StepperEncoder encoder("refs.srsdb", p, srs::Variant{});
    EXPECT_EQ(encoder.steps(1, m), 3);  // the thesis's encoding: the tests only
    std::vector<int> steps;
    const srs::JobStep log = [&](int done, int, const std::string&) {
        steps.push_back(done);
        return true;
    };
    const auto encodings = encoder.run({}, m, log);
    ASSERT_TRUE(encodings);
    ASSERT_EQ(encodings->tests.size(), 3u);
    EXPECT_TRUE(encodings->tests[0] && encodings->tests[1]);
    EXPECT_FALSE(encodings->tests[2]);
    EXPECT_NE(encodings->errors[2].find("/nonexistent/ghost.png"), std::string::npos);
    const std::vector<srs::ReferenceScene> refs{graf1(p)};
    const int runs = 2;
    const auto tests = srs::StepperMatcher(p, runs).run(*encodings, refs, m, log, 3, 3 + 3 * runs);
    ASSERT_TRUE(tests);
    for (std::size_t i = 1; i < steps.size(); ++i)
        EXPECT_LE(steps[i - 1], steps[i]);
    EXPECT_EQ(steps.back(), 3 + 3 * runs);
    // run k of graf3, all channels (mask 7), is queryScene's Π_s with seed k
    const auto& g3 = (*tests)[0];
    ASSERT_EQ(g3.runsByChannels[7].size(), std::size_t(runs));
    for (int k = 0; k < runs; ++k) {
        const auto q =
            srs::queryScene(*encodings->tests[0], refs, p, srs::Variant{}, std::uint64_t(k));
        ASSERT_EQ(g3.runsByChannels[7][std::size_t(k)].size(), 1u);
        EXPECT_DOUBLE_EQ(g3.runsByChannels[7][std::size_t(k)][0].nPercent, q.trace.pi[0].nPercent);
        EXPECT_DOUBLE_EQ(g3.runsByChannels[7][std::size_t(k)][0].gc, q.trace.pi[0].gc);
    }
    EXPECT_TRUE((*tests)[2].runsByChannels[7].empty());  // not encoded: never matched
    // decide each test's first run; judge and sum up
    std::vector<srs::SteppedTest> decided = *tests;
    for (auto& t : decided) {
        if (!t.runsByChannels[7].empty())
            t.trace = srs::decideScene(t.runsByChannels[7][0], p.decision, srs::Variant{});
        t.correctRuns = srs::decisionIsCorrect(t) ? runs : 0;
        t.runs.assign(std::size_t(t.error.empty() ? runs : 0), {});
    }
    EXPECT_TRUE(decided[0].trace.accepted());  // graf3 is graf1's place
    EXPECT_TRUE(srs::decisionIsCorrect(decided[0]));
    EXPECT_FALSE(decided[1].trace.accepted());  // box is not
    EXPECT_TRUE(srs::decisionIsCorrect(decided[1]));
    EXPECT_FALSE(srs::decisionIsCorrect(decided[2]));  // an error is wrong in every run
    const auto s = srs::summarise(decided);
    EXPECT_EQ(s.positives, 2);
    EXPECT_EQ(s.negatives, 1);
    EXPECT_EQ(s.decided, 2);
    EXPECT_EQ(s.runs, runs);
    EXPECT_DOUBLE_EQ(s.pAcc, 50.0);   // graf3's 2 runs of the positives' 4
    EXPECT_DOUBLE_EQ(s.pRej, 100.0);  // box's 2 of 2
    EXPECT_NEAR(s.pOverall, 100.0 * 4 / 6, 1e-12);
}

TEST(StepperSession, AnAblationReencodesTheReferencesAndACancelStops) {
    if (!haveSamples())
        GTEST_SKIP() << "opencv-doc samples are not installed";
    const srs::Parameters p;
    const auto m = manifest();
    const srs::Variant noRoi = srs::variantFromName("no_roi");
    const srs::StepperEncoder encoder("refs.srsdb", p, noRoi);
    const std::vector<srs::StepperReference> refs{{graf1(p), {sample("graf1.png")}}};
    EXPECT_EQ(encoder.steps(1, m), 4);
    const auto encodings = encoder.run(refs, m);
    ASSERT_TRUE(encodings);
    ASSERT_EQ(encodings->references.size(), 1u);
    // without ROIs the whole frame's keypoints are kept: more than the salient ones
    EXPECT_GT(encodings->references[0].cell.keypointCount(), refs[0].scene.cell.keypointCount());
    // cancelled at the second step: nothing
    const srs::JobStep stopAtOne = [](int done, int, const std::string&) { return done < 1; };
    EXPECT_FALSE(encoder.run(refs, m, stopAtOne));
    EXPECT_FALSE(srs::StepperMatcher(p, 3).run(*encodings, {}, m, stopAtOne));
    // a reference whose frames are gone is named
    const std::vector<srs::StepperReference> gone{{graf1(p), {"/nonexistent/graf1.png"}}};
    EXPECT_THROW((void)encoder.run(gone, m), srs::Error);
}
