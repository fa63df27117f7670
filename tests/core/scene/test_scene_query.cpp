// A reference that cannot be compared (here: descriptors of another width, as a
// foreign database could hold) is an error naming that reference, with one worker
// or several; the workers' threads neither lose it nor end the process.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/core.hpp>

#include "../../support/synthetic_world.hpp"
#include "srs/error.hpp"
#include "srs/features/repeatability.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

TEST(SceneQuery, AReferenceThatCannotBeComparedIsNamed) {
    const cv::Mat world = srs::testing::syntheticWorld(1, 900, 300, 90);
    srs::SceneCapture capture;
    capture.f1 = world(cv::Rect(40, 30, 320, 240)).clone();
    capture.f2 = world(cv::Rect(46, 30, 320, 240)).clone();  // camera moved right
    srs::Parameters single;
    single.features.threads = 1;
    const auto cell = srs::encodeScene(capture, single).cell;
    ASSERT_GT(cell.channel(srs::Channel::V).size(), 0u);
    srs::SceneCell foreign = cell;
    auto& v = foreign.channel(srs::Channel::V);
    v.descriptors = cv::Mat::ones(static_cast<int>(v.size()), 32, CV_32F);
    const std::vector<srs::ReferenceScene> refs{
        {"good-a", "a", cell}, {"foreign-b", "b", foreign}, {"good-c", "c", cell}};
    for (const int threads : {1, 2, 3}) {
        try {
            (void)srs::queryScene(cell, refs, srs::Parameters{}, srs::Variant{}, 0, threads);
            ADD_FAILURE() << "no error with " << threads << " threads";
        } catch (const srs::Error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("reference \"foreign-b\""), std::string::npos) << what;
            EXPECT_NE(what.find("descriptor widths differ"), std::string::npos) << what;
            EXPECT_EQ(e.kind(), srs::ErrorKind::BadInput);
        }
    }
}

namespace {

struct Verified {
    int all = 0;
    int correct = 0;  ///< within 5 px of where graf1→graf3's ground-truth homography puts it
};

Verified verifiedAgainstTruth(const srs::SceneComparison& cmp, const cv::Matx33d& h) {
    Verified v;
    for (const auto& r : cmp.matching.rows) {
        const cv::Vec3d q = h * cv::Vec3d(r.x1, r.y1, 1.0);
        v.all += 1;
        v.correct += std::hypot(q[0] / q[2] - r.x2, q[1] / q[2] - r.y2) < 5.0 ? 1 : 0;
    }
    return v;
}

}  // namespace

// graf1 against graf3, a change of viewpoint of about 40° with its ground-truth
// homography (opencv-doc's H1to3p.xml), with the real-photo profile. The similarity vote
// (features.consistency_*) keeps the matches of one turn and scale before RANSAC: the
// matches it verifies are the homography's at least as often as without it, it keeps
// nearly all the right ones and fewer wrong ones, and every verified match is one the
// vote kept.
TEST(SceneQuery, TheSimilarityVoteKeepsTheMatchesTheHomographyConfirms) {
    const std::filesystem::path samples(SRS_OPENCV_SAMPLES);
    for (const char* f : {"graf1.png", "graf3.png", "H1to3p.xml"})
        if (!std::filesystem::exists(samples / f))
            GTEST_SKIP() << f << " not installed (opencv-doc)";
    srs::Parameters voting =
        srs::loadParameters(SRS_SOURCE_DIR "/resources/params/real_photos.json");
    voting.features.threads = 1;
    ASSERT_GT(voting.features.consistencyAngleBin, 0);
    srs::Parameters plain = voting;
    plain.features.consistencyAngleBin = plain.features.consistencyScaleBin = 0;
    // single frames: the vote does not change an encoding
    const auto test = srs::encodeSceneCell(srs::loadSceneCapture(samples / "graf1.png"), voting);
    const srs::ReferenceScene graf3{
        "graf3", "graf",
        srs::encodeSceneCell(srs::loadSceneCapture(samples / "graf3.png"), voting)};
    const cv::Matx33d h = srs::readHomography(samples / "H1to3p.xml");
    const auto withVote = srs::compareScenes(test, graf3, voting, srs::Variant{}, 1);
    const auto without = srs::compareScenes(test, graf3, plain, srs::Variant{}, 1);
    const Verified a = verifiedAgainstTruth(withVote, h);
    const Verified b = verifiedAgainstTruth(without, h);
    ASSERT_GT(a.all, 0);
    ASSERT_GT(b.all, 0);
    EXPECT_GE(a.correct * b.all, b.correct * a.all)
        << a.correct << "/" << a.all << " against " << b.correct << "/" << b.all;
    // and it drops the wrong ones, not the right ones: at least 90 % of the right matches
    // verified without it are still verified with it
    EXPECT_GE(10 * a.correct, 9 * b.correct) << a.correct << " against " << b.correct;
    EXPECT_LT(a.all - a.correct, b.all - b.correct);
    for (int c = 0; c < 3; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        const auto& vote = withVote.similarity[cu];
        const auto& e = withVote.epipolar[cu];
        ASSERT_EQ(e.inliers.size(), withVote.matches[cu].matches.size());
        for (std::size_t i = 0; i < e.inliers.size(); ++i) {
            if (e.inliers[i]) {
                EXPECT_TRUE(vote.kept[i]) << "channel " << c << ", match " << i;
            }
        }
        EXPECT_EQ(without.similarity[cu].keptCount,
                  static_cast<int>(without.matches[cu].matches.size()));
    }
    std::cout << "graf1 vs graf3: verified " << a.correct << " of " << a.all
              << " right with the vote, " << b.correct << " of " << b.all << " without\n";
}
