// The demo database controller (srs/session/demo_database.hpp), Qt-free: five scenes
// from the opencv-doc photos (two of them sideways pairs) and a manifest of four tests
// that srs's own reader accepts; a cancel or a missing photo leaves nothing behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "../../support/scratch_folder.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/session/demo_database.hpp"

namespace fs = std::filesystem;

namespace {
// This program's own folder, removed at exit.
const fs::path& scratch() {
    static const srs::testing::ScratchFolder folder("srs-demo-");
    return folder.path();
}
bool haveSamples() {
    return fs::exists(fs::path(SRS_OPENCV_SAMPLES) / "aloeL.jpg");
}
}  // namespace

TEST(DemoDatabase, FiveScenesAndAManifestTheReaderAccepts) {
    if (!haveSamples())
        GTEST_SKIP() << "opencv-doc samples are not installed";
    const auto db = scratch() / "sub" / "demo.srsdb";
    EXPECT_EQ(srs::DemoDatabaseBuilder::manifestPathFor(db), scratch() / "sub" / "demo.tests.json");
    std::vector<int> steps;
    ASSERT_TRUE(
        srs::DemoDatabaseBuilder(SRS_OPENCV_SAMPLES, db).run([&](int d, int, const std::string&) {
            steps.push_back(d);
            return true;
        }));
    EXPECT_EQ(steps, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    EXPECT_FALSE(fs::exists(db.string() + ".part"));
    const auto opened = srs::ReferenceDatabase::open(db);
    const auto scenes = opened.listScenes();
    ASSERT_EQ(int(scenes.size()), srs::DemoDatabaseBuilder::sceneCount());
    EXPECT_EQ(scenes[0].name, "aloe");
    EXPECT_TRUE(scenes[0].hasDepth);   // aloeL + aloeR
    EXPECT_FALSE(scenes[2].hasDepth);  // graf1 alone
    const auto manifest =
        srs::readRecognitionManifest(srs::DemoDatabaseBuilder::manifestPathFor(db));
    EXPECT_EQ(manifest.references.size(), 5u);
    ASSERT_EQ(manifest.tests.size(), 4u);
    EXPECT_EQ(manifest.tests[0].expect, std::vector<std::string>{"graffiti"});
    EXPECT_TRUE(manifest.tests[3].expect.empty());  // baboon: a negative
}

TEST(DemoDatabase, ACancelOrAMissingPhotoLeavesNothing) {
    if (!haveSamples())
        GTEST_SKIP() << "opencv-doc samples are not installed";
    const auto db = scratch() / "cancelled.srsdb";
    EXPECT_FALSE(
        srs::DemoDatabaseBuilder(SRS_OPENCV_SAMPLES, db).run([](int d, int, const std::string&) {
            return d < 2;
        }));
    EXPECT_FALSE(fs::exists(db));
    EXPECT_FALSE(fs::exists(db.string() + ".part"));
    const auto elsewhere = scratch() / "nophotos.srsdb";
    try {
        (void)srs::DemoDatabaseBuilder(scratch() / "empty", elsewhere).run();
        FAIL() << "no error";
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("aloeL.jpg: demo photo not found"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(elsewhere));
}
