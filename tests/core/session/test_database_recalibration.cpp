// The studio's recalibration after an edit (database_recalibration.hpp): the stored
// calibration of a database made with decision.calibrated is brought up to date, only
// the changed scene's pairs are compared again, a cancel writes nothing, and a database
// made with the thesis's parameters is left alone.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../../support/scratch_folder.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"
#include "srs/scene/decision_calibration.hpp"
#include "srs/session/database_recalibration.hpp"

namespace fs = std::filesystem;

namespace {

srs::Parameters calibrated() {
    srs::Parameters p;
    p.features.threads = 1;
    p.features.workingLongSide = 320;  // small frames: a quick test
    p.decision.calibrated = true;
    return p;
}

fs::path databaseOf(const srs::testing::ScratchFolder& dir, const srs::Parameters& p) {
    const fs::path path = dir.path() / "r.srsdb";
    auto db = srs::ReferenceDatabase::create(path);
    for (const char* name : {"graf1.png", "box.png", "home.jpg"})
        db.addScene(srs::encodeNewScene(name, name, {fs::path(SRS_OPENCV_SAMPLES) / name}, {}, p));
    return path;
}

bool samplesPresent() {
    for (const char* name : {"graf1.png", "box.png", "home.jpg"})
        if (!fs::exists(fs::path(SRS_OPENCV_SAMPLES) / name))
            return false;
    return true;
}

}  // namespace

TEST(DatabaseRecalibration, BringsTheStoredCalibrationUpToDateAfterAnEdit) {
    if (!samplesPresent())
        GTEST_SKIP() << "opencv-doc samples not installed";
    const srs::testing::ScratchFolder dir("srs-recalibration-");
    const srs::Parameters p = calibrated();
    const fs::path path = databaseOf(dir, p);
    const std::uint64_t hash = srs::calibrationHash(p);
    EXPECT_FALSE(srs::ReferenceDatabase::open(path).calibration(hash).has_value());

    int steps = 0, lastTotal = -1;
    const auto first = srs::recalibrateDatabase(path, [&](int done, int total, const std::string&) {
        EXPECT_LE(done, total);
        ++steps;
        lastTotal = total;
        return true;
    });
    ASSERT_TRUE(first.calibrated);
    EXPECT_FALSE(first.stopped);
    EXPECT_EQ(first.calibration.crossPlace, 6u);  // 3 references of 3 places, ordered pairs
    EXPECT_EQ(first.calibration.reused, 0u);
    EXPECT_EQ(lastTotal, 6);
    EXPECT_GE(steps, 1);
    const auto stored = srs::ReferenceDatabase::open(path).calibration(hash);
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(srs::calibrationFromJson(*stored, "stored").comparisons.size(), 6u);

    // a rename changes that scene's fingerprint: its 4 pairs are compared again, 2 reused
    {
        auto db = srs::ReferenceDatabase::open(path);
        db.renameScene(db.listScenes().front().id, "graffiti");
    }
    // cancelled at the first step: nothing is written, the stored calibration stays
    const auto cancelled =
        srs::recalibrateDatabase(path, [](int, int, const std::string&) { return false; });
    EXPECT_TRUE(cancelled.stopped);
    EXPECT_EQ(srs::ReferenceDatabase::open(path).calibration(hash), stored);

    const auto second = srs::recalibrateDatabase(path);
    EXPECT_EQ(second.calibration.crossPlace, 6u);
    EXPECT_EQ(second.calibration.reused, 2u);
    const auto again = srs::ReferenceDatabase::open(path).calibration(hash);
    ASSERT_TRUE(again.has_value());
    bool renamed = false, old = false;
    for (const auto& x : srs::calibrationFromJson(*again, "again").comparisons) {
        renamed = renamed || x.test == "graffiti" || x.reference == "graffiti";
        old = old || x.test == "graf1.png" || x.reference == "graf1.png";
    }
    EXPECT_TRUE(renamed);
    EXPECT_FALSE(old);
}

TEST(DatabaseRecalibration, LeavesADatabaseOfTheThesisParametersAlone) {
    if (!samplesPresent())
        GTEST_SKIP() << "opencv-doc samples not installed";
    const srs::testing::ScratchFolder dir("srs-recalibration-");
    srs::Parameters thesis;
    thesis.features.threads = 1;
    thesis.features.workingLongSide = 320;
    const fs::path path = databaseOf(dir, thesis);
    const auto r = srs::recalibrateDatabase(path);
    EXPECT_FALSE(r.calibrated);
    EXPECT_EQ(r.calibration.comparisons.size(), 0u);
    auto p = thesis;
    p.decision.calibrated = true;  // the same calibrationHash: the decision is not in it
    EXPECT_FALSE(srs::ReferenceDatabase::open(path).calibration(srs::calibrationHash(p)));
    EXPECT_THROW((void)srs::recalibrateDatabase(dir.path() / "missing.srsdb"), srs::Error);
}
