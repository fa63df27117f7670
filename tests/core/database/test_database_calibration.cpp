// A database's calibration with synthetic same-place views (issue 15): made from the
// frames the database names, kept across queries, made for new scenes only, sampled past
// calibration_max_pairs / views references, and a scene whose frames are gone named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "srs/database/database_calibration.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"

namespace fs = std::filesystem;

namespace {

class TempDir {
  public:
    TempDir() {
        path_ = fs::temp_directory_path() / ("srs-calibration-test-" + std::to_string(::getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    fs::path operator/(const std::string& name) const { return path_ / name; }

  private:
    fs::path path_;
};

srs::Parameters calibratedWithViews(int views) {
    srs::Parameters p;
    p.features.threads = 1;
    p.features.workingLongSide = 320;  // small frames: a quick test
    p.decision.calibrated = true;
    p.decision.calibrationSyntheticViews = views;
    return p;
}

/// Adds the opencv-doc photo `name`, copied into `dir`, as a single-frame scene of its own place.
void addPhoto(srs::ReferenceDatabase& db, const TempDir& dir, const std::string& name,
              const srs::Parameters& p) {
    const fs::path copy = dir / name;
    fs::copy_file(fs::path(SRS_OPENCV_SAMPLES) / name, copy, fs::copy_options::overwrite_existing);
    db.addScene(srs::encodeNewScene(name, name, {copy}, {}, p));
}

std::size_t syntheticCount(const srs::DecisionCalibration& c) {
    std::size_t n = 0;
    for (const auto& x : c.comparisons)
        n += x.synthetic ? 1 : 0;
    return n;
}

bool anyNoteContains(const std::vector<std::string>& notes, const std::string& text) {
    for (const auto& n : notes)
        if (n.find(text) != std::string::npos)
            return true;
    return false;
}

TEST(DatabaseCalibration, SyntheticViewsAreMadeFromTheFramesKeptAndMadeForNewScenesOnly) {
    if (!fs::exists(fs::path(SRS_OPENCV_SAMPLES) / "graf1.png"))
        GTEST_SKIP() << "opencv-doc samples not installed";
    const TempDir dir;
    const srs::Parameters p = calibratedWithViews(1);
    auto db = srs::ReferenceDatabase::create(dir / "c.srsdb");
    for (const char* name : {"graf1.png", "box.png", "home.jpg"})
        addPhoto(db, dir, name, p);
    auto references = srs::loadReferences(db);

    std::vector<std::string> notes;
    const srs::DecisionCalibration made =
        srs::databaseCalibration(db, references, p, true, 2, &notes, true);
    EXPECT_EQ(made.crossPlace, 6u);  // 3 places, every ordered pair
    ASSERT_EQ(syntheticCount(made), 3u);
    EXPECT_EQ(made.synthetic, 3u);
    EXPECT_EQ(made.reused, 0u);
    // the same views as syntheticSamePlaceComparisons makes from the files themselves
    std::vector<srs::SceneCapture> frames;
    for (const auto& r : references)
        frames.push_back(srs::loadSceneCapture(dir / r.id));
    const auto direct = srs::syntheticSamePlaceComparisons(references, frames, p, 1, 1);
    ASSERT_EQ(direct.size(), 3u);
    for (const auto& d : direct) {
        bool found = false;
        for (const auto& x : made.comparisons)
            if (x.synthetic && x.testFingerprint == d.testFingerprint) {
                found = true;
                EXPECT_EQ(x.gc, d.gc) << d.test;
                EXPECT_EQ(x.nPercent, d.nPercent) << d.test;
            }
        EXPECT_TRUE(found) << d.test;
    }

    // a query keeps the stored views: nothing new, nothing missing
    notes.clear();
    const srs::DecisionCalibration kept =
        srs::databaseCalibration(db, references, p, true, 2, &notes, false);
    EXPECT_EQ(kept.comparisons.size(), made.comparisons.size());
    EXPECT_EQ(kept.reused, kept.comparisons.size());
    EXPECT_FALSE(anyNoteContains(notes, "synthetic"));

    // a new scene: the query says its views are missing, db calibrate makes them alone
    addPhoto(db, dir, "building.jpg", p);
    references = srs::loadReferences(db);
    notes.clear();
    const srs::DecisionCalibration queried =
        srs::databaseCalibration(db, references, p, true, 2, &notes, false);
    EXPECT_EQ(syntheticCount(queried), 3u);
    EXPECT_TRUE(anyNoteContains(notes, "1 of 4 sampled references have no synthetic"));
    notes.clear();
    std::size_t progressTotal = 0;
    const srs::DecisionCalibration calibrated =
        srs::databaseCalibration(db, references, p, true, 2, &notes, true,
                                 [&](std::size_t, std::size_t total) { progressTotal = total; });
    EXPECT_EQ(syntheticCount(calibrated), 4u);
    EXPECT_EQ(progressTotal, 1u);  // one new view, the others kept
    EXPECT_EQ(calibrated.reused, calibrated.comparisons.size() - 1);
}

TEST(DatabaseCalibration, ASceneWhoseFramesAreGoneIsNamedAndTheViewsAreSampled) {
    if (!fs::exists(fs::path(SRS_OPENCV_SAMPLES) / "graf1.png"))
        GTEST_SKIP() << "opencv-doc samples not installed";
    const TempDir dir;
    srs::Parameters p = calibratedWithViews(2);
    auto db = srs::ReferenceDatabase::create(dir / "c.srsdb");
    for (const char* name : {"graf1.png", "box.png", "home.jpg"})
        addPhoto(db, dir, name, p);
    fs::remove(dir / "box.png");
    const auto references = srs::loadReferences(db);
    std::vector<std::string> notes;
    const srs::DecisionCalibration c =
        srs::databaseCalibration(db, references, p, false, 2, &notes, true);
    EXPECT_EQ(syntheticCount(c), 4u);  // two views each of graf1 and home
    EXPECT_TRUE(anyNoteContains(notes, "no synthetic views of \"box.png\""));
    EXPECT_TRUE(anyNoteContains(notes, "box.png: no such file"));

    // calibration_max_pairs 2 with 2 views: one reference gets views, the same one each time
    fs::copy_file(fs::path(SRS_OPENCV_SAMPLES) / "box.png", dir / "box.png");
    p.decision.calibrationMaxPairs = 2;
    const srs::DecisionCalibration sampled =
        srs::databaseCalibration(db, references, p, false, 2, nullptr, true);
    const srs::DecisionCalibration again =
        srs::databaseCalibration(db, references, p, false, 2, nullptr, true);
    std::string sampledReference;
    for (const auto& x : sampled.comparisons)
        if (x.synthetic)
            sampledReference = x.reference;
    EXPECT_EQ(syntheticCount(sampled), 2u);
    EXPECT_EQ(syntheticCount(again), 2u);
    for (const auto& x : again.comparisons) {
        if (x.synthetic) {
            EXPECT_EQ(x.reference, sampledReference);
        }
    }
}

}  // namespace
