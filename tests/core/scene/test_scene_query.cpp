// A reference that cannot be compared (here: descriptors of another width, as a
// foreign database could hold) is an error naming that reference, with one worker
// or several; the workers' threads neither lose it nor end the process.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "../../support/synthetic_world.hpp"
#include "srs/error.hpp"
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
