// A database remembers its parameters (schema 7): the first scene's encoding or the
// parameters it was made with become its own, a scene encoded otherwise is refused by
// name, a --params file applies over the database's own, a file that changes the
// encoding of a database with scenes is refused naming the keys, the parameters change
// only with the encoding of every scene (in one transaction), an older database takes
// its first scene's, and a recovered copy keeps them.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../../support/random_scene.hpp"
#include "srs/database/database_parameters.hpp"
#include "srs/database/database_recovery.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/error.hpp"

namespace fs = std::filesystem;
using srs::testing::randomScene;

namespace {

struct TempDir {
    fs::path path = fs::temp_directory_path() /
                    ("srs-dbparams-" + std::to_string(::getpid()) + "-" +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    TempDir() {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    fs::path operator/(const std::string& name) const { return path / name; }
};

/// The real-photo profile's encoding keys, as resources/params/real_photos.json sets them.
srs::Parameters realPhotos() {
    srs::Parameters p;
    p.features.workingLongSide = 640;
    p.features.keypointBudgetMin = 60;
    p.features.keypointBudgetMax = 150;
    p.decision.calibrated = true;
    return p;
}

/// A random scene stamped as encoded with `p` (its cell's hash and its JSON).
srs::NewScene sceneEncodedWith(const std::string& name, const srs::Parameters& p,
                               std::uint64_t seed) {
    auto s = randomScene(name, 5, seed);
    s.cell.parametersHash = srs::encodingHash(p);
    s.parametersJson = srs::toJson(p);
    return s;
}

void writeFile(const fs::path& p, const std::string& text) {
    std::ofstream(p) << text;
}

std::string messageOf(const std::function<void()>& f, srs::ErrorKind* kind = nullptr) {
    try {
        f();
    } catch (const srs::Error& e) {
        if (kind)
            *kind = e.kind();
        return e.what();
    }
    return {};
}

}  // namespace

TEST(DatabaseParameters, TheFirstSceneGivesANewDatabaseItsOwn) {
    TempDir dir;
    auto db = srs::ReferenceDatabase::create(dir / "d.srsdb");
    EXPECT_FALSE(db.storedParameters().has_value());
    const auto none = srs::databaseParameters(db);
    EXPECT_EQ(srs::encodingHash(none.parameters), srs::encodingHash(srs::Parameters{}));
    EXPECT_NE(none.profile.find("the thesis defaults"), std::string::npos) << none.profile;

    db.addScene(sceneEncodedWith("first", realPhotos(), 1));
    const auto stored = db.storedParameters();
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->encodingHash, srs::encodingHash(realPhotos()));
    EXPECT_NE(stored->profile.find("\"first\""), std::string::npos) << stored->profile;
    const auto own = srs::databaseParameters(db);
    EXPECT_EQ(own.parameters.features.workingLongSide, 640);
    EXPECT_TRUE(own.parameters.decision.calibrated);
}

TEST(DatabaseParameters, ASceneEncodedOtherwiseIsRefusedNamingTheKeys) {
    TempDir dir;
    auto db = srs::ReferenceDatabase::create(dir / "d.srsdb");
    srs::storeDatabaseParameters(db, realPhotos(), "real_photos.json");
    db.addScene(sceneEncodedWith("a", realPhotos(), 1));
    srs::ErrorKind kind{};
    const std::string m =
        messageOf([&] { db.addScene(sceneEncodedWith("b", srs::Parameters{}, 2)); }, &kind);
    EXPECT_EQ(kind, srs::ErrorKind::BadInput);
    EXPECT_NE(m.find("\"b\""), std::string::npos) << m;
    EXPECT_NE(m.find("features.working_long_side 640 -> 0"), std::string::npos) << m;
    EXPECT_NE(m.find("real_photos.json"), std::string::npos) << m;
    EXPECT_EQ(db.sceneCount(), 1u);
    // the decision keys are not the encoding: such a scene is welcome
    srs::Parameters decided = realPhotos();
    decided.decision.calibrated = false;
    db.addScene(sceneEncodedWith("c", decided, 3));
    EXPECT_EQ(db.sceneCount(), 2u);
}

TEST(DatabaseParameters, AParametersFileAppliesOverTheDatabasesOwn) {
    TempDir dir;
    auto db = srs::ReferenceDatabase::create(dir / "d.srsdb");
    srs::storeDatabaseParameters(db, realPhotos(), "real_photos.json");
    db.addScene(sceneEncodedWith("a", realPhotos(), 1));
    writeFile(dir / "tweak.json", R"({"decision": {"calibrated": false}})");
    const auto inUse = srs::databaseParameters(db, dir / "tweak.json");
    EXPECT_EQ(inUse.parameters.features.workingLongSide, 640);  // the database's
    EXPECT_FALSE(inUse.parameters.decision.calibrated);         // the file's
    EXPECT_EQ(inUse.profile, "the database's own (real_photos.json), with tweak.json over them");
    EXPECT_EQ(inUse.stored, "real_photos.json, with tweak.json over them");
    // without the file: the database's own, so named
    EXPECT_EQ(srs::databaseParameters(db).profile, "the database's own (real_photos.json)");
}

TEST(DatabaseParameters, AFileThatChangesTheEncodingIsRefusedNamingTheKeys) {
    TempDir dir;
    auto db = srs::ReferenceDatabase::create(dir / "d.srsdb");
    srs::storeDatabaseParameters(db, realPhotos(), "real_photos.json");
    writeFile(dir / "other.json", R"({"features": {"working_long_side": 512}})");
    // no scene yet: nothing to mix, any encoding is taken
    EXPECT_EQ(srs::databaseParameters(db, dir / "other.json").parameters.features.workingLongSide,
              512);
    db.addScene(sceneEncodedWith("a", realPhotos(), 1));
    srs::ErrorKind kind{};
    const std::string m =
        messageOf([&] { (void)srs::databaseParameters(db, dir / "other.json"); }, &kind);
    EXPECT_EQ(kind, srs::ErrorKind::BadInput);
    EXPECT_NE(m.find("other.json"), std::string::npos) << m;
    EXPECT_NE(m.find("features.working_long_side 640 -> 512"), std::string::npos) << m;
    EXPECT_NE(m.find("1 scenes"), std::string::npos) << m;
}

TEST(DatabaseParameters, TheyChangeOnlyWithTheEncodingOfEveryScene) {
    TempDir dir;
    auto db = srs::ReferenceDatabase::create(dir / "d.srsdb");
    const auto a = db.addScene(sceneEncodedWith("a", realPhotos(), 1));
    const auto b = db.addScene(sceneEncodedWith("b", realPhotos(), 2));
    const srs::Parameters thesis;
    srs::ErrorKind kind{};
    EXPECT_NE(messageOf([&] { srs::storeDatabaseParameters(db, thesis, "thesis"); }, &kind)
                  .find("2 scenes are encoded otherwise"),
              std::string::npos);
    EXPECT_EQ(kind, srs::ErrorKind::BadInput);

    const auto newA = sceneEncodedWith("a", thesis, 3);
    const auto newB = sceneEncodedWith("b", thesis, 4);
    const srs::StoredParameters next{srs::toJson(thesis), srs::encodingHash(thesis), "thesis", {}};
    // one scene of two: refused, and the transaction leaves scene a as it was
    EXPECT_THROW(db.updateEncodings({{a, &newA.cell, &newA.parametersJson}}, next), srs::Error);
    EXPECT_EQ(db.scene(a).summary.parametersHash, srs::encodingHash(realPhotos()));
    EXPECT_EQ(db.storedParameters()->encodingHash, srs::encodingHash(realPhotos()));
    // both: the cells and the parameters together
    db.updateEncodings(
        {{a, &newA.cell, &newA.parametersJson}, {b, &newB.cell, &newB.parametersJson}}, next);
    EXPECT_EQ(db.scene(a).summary.parametersHash, srs::encodingHash(thesis));
    EXPECT_EQ(db.scene(b).summary.parametersHash, srs::encodingHash(thesis));
    EXPECT_EQ(db.storedParameters()->encodingHash, srs::encodingHash(thesis));
    EXPECT_EQ(db.storedParameters()->profile, "thesis");
}

TEST(DatabaseParameters, ASchemaSixDatabaseTakesItsFirstScenes) {
    TempDir dir;
    const auto path = dir / "old.srsdb";
    {
        auto db = srs::ReferenceDatabase::create(path);
        db.addScene(sceneEncodedWith("first", realPhotos(), 1));
        db.addScene(sceneEncodedWith("second", realPhotos(), 2));
    }
    // what schema 6 was: no table of the database's parameters
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.string().c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "DROP TABLE database_parameters; PRAGMA user_version = 6", nullptr,
                           nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);

    const auto db = srs::ReferenceDatabase::open(path);
    EXPECT_EQ(db.schemaVersion(), 7);
    const auto stored = db.storedParameters();
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->json, srs::toJson(realPhotos()));
    EXPECT_EQ(stored->encodingHash, srs::encodingHash(realPhotos()));
    EXPECT_EQ(stored->profile, "the encoding of its first scene, \"first\"");
    EXPECT_EQ(srs::databaseParameters(db).parameters.features.workingLongSide, 640);
}

TEST(DatabaseParameters, ARecoveredCopyKeepsThem) {
    TempDir dir;
    {
        auto db = srs::ReferenceDatabase::create(dir / "d.srsdb");
        srs::storeDatabaseParameters(db, realPhotos(), "real_photos.json");
        db.addScene(sceneEncodedWith("a", realPhotos(), 1));
    }
    const auto r = srs::recoverDatabase(dir / "d.srsdb", dir / "copy.srsdb");
    EXPECT_EQ(r.recovered.size(), 1u);
    const auto copy = srs::ReferenceDatabase::open(dir / "copy.srsdb");
    ASSERT_TRUE(copy.storedParameters().has_value());
    EXPECT_EQ(copy.storedParameters()->profile, "real_photos.json");
    EXPECT_EQ(copy.storedParameters()->encodingHash, srs::encodingHash(realPhotos()));
}
