// The SQLite reference database: transactions, integrity on open, migrations,
// damaged and foreign files left untouched, and a kill in the middle of a
// batch import that loses nothing committed and leaves nothing half written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <thread>

#include "../../support/random_scene.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"
#include "srs/scene/scene_cell_file.hpp"

namespace fs = std::filesystem;
using srs::testing::randomScene;

namespace {

class TempDir {
  public:
    TempDir() {
        path_ = fs::temp_directory_path() /
                ("srs-db-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    fs::path operator/(const std::string& name) const { return path_ / name; }

  private:
    static inline int counter_ = 0;
    fs::path path_;
};

std::string fileBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

srs::ErrorKind openErrorKind(const fs::path& p, std::string* message = nullptr) {
    try {
        (void)srs::ReferenceDatabase::open(p);
    } catch (const srs::Error& e) {
        if (message)
            *message = e.what();
        return e.kind();
    }
    return srs::ErrorKind::Internal;  // no error
}

/// Runs body(w) in `processes` forked children at once, w = 0 .. processes - 1; each
/// child exits with body's result, or 1 after printing what it threw. Returns the exit
/// codes in order (-1 for a child that did not exit normally or could not be forked).
std::vector<int> exitCodesOfProcesses(int processes, const std::function<int(int)>& body) {
    std::vector<pid_t> children;
    for (int w = 0; w < processes; ++w) {
        const pid_t child = ::fork();
        if (child == 0) {
            int code = 0;
            try {
                code = body(w);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "process %d: %s\n", w, e.what());
                code = 1;
            }
            ::_exit(code);
        }
        children.push_back(child);
    }
    std::vector<int> codes;
    for (const pid_t child : children) {
        int status = 0;
        const bool exited = child > 0 && ::waitpid(child, &status, 0) == child && WIFEXITED(status);
        codes.push_back(exited ? WEXITSTATUS(status) : -1);
    }
    return codes;
}

}  // namespace

TEST(ReferenceDatabase, AddListShowAndEdit) {
    TempDir dir;
    auto db = srs::ReferenceDatabase::create(dir / "refs.srsdb");
    EXPECT_EQ(db.schemaVersion(), srs::kDatabaseSchemaVersion);
    const auto a = randomScene("Art", 5, 1);
    const auto id = db.addScene(a);
    auto b = randomScene("Books", 3, 2);
    b.place = "Shelf";
    db.addScene(b);
    EXPECT_EQ(db.sceneCount(), 2u);
    const auto list = db.listScenes();
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0].name, "Art");
    EXPECT_EQ(list[0].place, "Art");  // default place: its name
    EXPECT_EQ(list[1].place, "Shelf");
    EXPECT_EQ(list[0].keypoints, 15u);
    EXPECT_EQ(list[0].framePaths, a.framePaths);
    EXPECT_EQ(list[0].tags, std::vector<std::string>{"indoor"});
    const auto record = db.scene(id);
    EXPECT_TRUE(srs::identical(record.cell, a.cell));
    EXPECT_EQ(record.thumbnailPng, a.thumbnailPng);

    db.renameScene(id, "Art gallery");
    db.setTags(id, {"museum", "indoor", "museum"});
    db.setNotes(id, "view 1 and 5");
    db.setPlace(id, "Gallery");
    const auto edited = db.scene(id).summary;
    EXPECT_EQ(edited.name, "Art gallery");
    EXPECT_EQ(edited.tags, (std::vector<std::string>{"indoor", "museum"}));
    EXPECT_EQ(edited.notes, "view 1 and 5");
    EXPECT_EQ(edited.place, "Gallery");
    // one scene's summary, as the list has it, without the list
    const auto one = db.sceneSummary(id);
    ASSERT_TRUE(one.has_value());
    const auto listed = db.listScenes();
    EXPECT_EQ(one->name, listed[0].name);
    EXPECT_EQ(one->place, listed[0].place);
    EXPECT_EQ(one->tags, listed[0].tags);
    EXPECT_EQ(one->notes, listed[0].notes);
    EXPECT_EQ(one->created, listed[0].created);
    EXPECT_EQ(one->framePaths, listed[0].framePaths);
    EXPECT_EQ(one->keypoints, listed[0].keypoints);
    EXPECT_EQ(db.sceneSummary(listed[1].id)->name, "Books");
    EXPECT_FALSE(db.sceneSummary(id + 100).has_value());

    auto changed = a.cell;
    changed.parametersHash = 43;
    changed.channels[0].keypoints.pop_back();
    changed.channels[0].descriptors = changed.channels[0].descriptors.rowRange(0, 4).clone();
    db.updateEncoding(id, changed, R"({"x":1})");
    EXPECT_EQ(db.scene(id).summary.parametersHash, 43u);
    EXPECT_EQ(db.scene(id).summary.keypoints, 14u);

    db.removeScene(id);
    EXPECT_EQ(db.sceneCount(), 1u);
    EXPECT_FALSE(db.findScene("Art gallery").has_value());
}

TEST(ReferenceDatabase, BadEditsAreRejectedAndChangeNothing) {
    TempDir dir;
    auto db = srs::ReferenceDatabase::create(dir / "refs.srsdb");
    db.addScene(randomScene("Art", 2, 1));
    const auto books = db.addScene(randomScene("Books", 2, 2));
    EXPECT_THROW(db.addScene(randomScene("Art", 2, 3)), srs::Error);
    EXPECT_THROW(db.renameScene(books, "Art"), srs::Error);
    EXPECT_THROW(db.renameScene(books, ""), srs::Error);
    EXPECT_THROW(db.removeScene(999), srs::Error);
    EXPECT_THROW((void)db.scene(999), srs::Error);
    EXPECT_EQ(db.sceneCount(), 2u);
    EXPECT_EQ(db.scene(books).summary.name, "Books");
    EXPECT_THROW((void)srs::ReferenceDatabase::create(dir / "refs.srsdb"),
                 srs::Error);  // never overwrite
}

TEST(ReferenceDatabase, ReopenKeepsEverything) {
    TempDir dir;
    {
        auto db = srs::ReferenceDatabase::create(dir / "refs.srsdb");
        db.addScene(randomScene("Art", 4, 1));
    }
    auto db = srs::ReferenceDatabase::open(dir / "refs.srsdb");
    ASSERT_EQ(db.sceneCount(), 1u);
    EXPECT_TRUE(srs::identical(db.scene(*db.findScene("Art")).cell, randomScene("Art", 4, 1).cell));
}

TEST(ReferenceDatabase, ForeignFilesAreRefusedAndLeftUntouched) {
    TempDir dir;
    const auto text = dir / "notes.srsdb";
    { std::ofstream(text) << "this is not a database\n"; }
    const auto before = fileBytes(text);
    std::string message;
    EXPECT_EQ(openErrorKind(text, &message), srs::ErrorKind::Corrupt);
    EXPECT_NE(message.find("notes.srsdb"), std::string::npos);
    EXPECT_EQ(fileBytes(text), before);

    // an SQLite database of another application
    const auto other = dir / "other.sqlite";
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(other.string().c_str(), &raw), SQLITE_OK);
    sqlite3_exec(raw, "CREATE TABLE t(x); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
    const auto otherBefore = fileBytes(other);
    EXPECT_EQ(openErrorKind(other, &message), srs::ErrorKind::Corrupt);
    EXPECT_NE(message.find("not an srs reference database"), std::string::npos);
    EXPECT_EQ(fileBytes(other), otherBefore);
    EXPECT_EQ(openErrorKind(dir / "missing.srsdb"), srs::ErrorKind::Io);
}

TEST(ReferenceDatabase, DamagedFileIsRefusedAndLeftUntouched) {
    TempDir dir;
    const auto path = dir / "refs.srsdb";
    {
        auto db = srs::ReferenceDatabase::create(path);
        for (int i = 0; i < 20; ++i)
            db.addScene(randomScene("scene" + std::to_string(i), 20, i));
        sqlite3* raw = nullptr;
        sqlite3_open(path.string().c_str(), &raw);
        sqlite3_exec(raw, "PRAGMA wal_checkpoint(TRUNCATE)", nullptr, nullptr, nullptr);
        sqlite3_close(raw);
    }
    // overwrite pages 3.. with garbage (the header page stays valid)
    std::string bytes = fileBytes(path);
    ASSERT_GT(bytes.size(), 4096u * 6);
    std::mt19937 rng(5);
    for (std::size_t i = 4096 * 2; i < 4096 * 5; ++i)
        bytes[i] = static_cast<char>(rng());
    { std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes; }
    std::string message;
    EXPECT_EQ(openErrorKind(path, &message), srs::ErrorKind::Corrupt) << message;
    EXPECT_NE(message.find("refs.srsdb"), std::string::npos);
    EXPECT_EQ(fileBytes(path), bytes);
}

TEST(ReferenceDatabase, NewerSchemaIsRefused) {
    TempDir dir;
    const auto path = dir / "refs.srsdb";
    { auto db = srs::ReferenceDatabase::create(path); }
    sqlite3* raw = nullptr;
    sqlite3_open(path.string().c_str(), &raw);
    sqlite3_exec(raw, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
    std::string message;
    EXPECT_EQ(openErrorKind(path, &message), srs::ErrorKind::Corrupt);
    EXPECT_NE(message.find("schema version 99"), std::string::npos);
}

TEST(ReferenceDatabase, SchemaOneIsMigrated) {
    TempDir dir;
    const auto path = dir / "old.srsdb";
    // a version-1 database as srs 0.1 before places wrote it
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.string().c_str(), &raw), SQLITE_OK);
    const std::string cell = srs::serialiseSceneCell(randomScene("Old", 2, 9).cell);
    sqlite3_exec(
        raw,
        "PRAGMA application_id = 1397904196; PRAGMA user_version = 1;"
        "CREATE TABLE scenes (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, created TEXT NOT "
        "NULL,"
        " frames TEXT NOT NULL, thumbnail BLOB, notes TEXT NOT NULL DEFAULT '', parameters TEXT "
        "NOT NULL,"
        " parameters_hash TEXT NOT NULL, keypoints INTEGER NOT NULL, has_depth INTEGER NOT NULL,"
        " cell BLOB NOT NULL);"
        "CREATE TABLE tags (scene_id INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,"
        " tag TEXT NOT NULL, PRIMARY KEY (scene_id, tag));",
        nullptr, nullptr, nullptr);
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(raw,
                       "INSERT INTO scenes(name, created, frames, parameters, parameters_hash, "
                       "keypoints, has_depth,"
                       " cell) VALUES ('Old', '2026-01-01T00:00:00Z', '[\"a.png\"]', '{}', "
                       "'000000000000002a', 6, 1, ?)",
                       -1, &s, nullptr);
    sqlite3_bind_blob(s, 1, cell.data(), static_cast<int>(cell.size()), SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(s), SQLITE_DONE);
    sqlite3_finalize(s);
    ASSERT_EQ(sqlite3_exec(raw, "INSERT INTO tags(scene_id, tag) VALUES (1, 'kept')", nullptr,
                           nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);

    auto db = srs::ReferenceDatabase::open(path);
    EXPECT_EQ(db.schemaVersion(), srs::kDatabaseSchemaVersion);  // 1 -> ... -> 5
    const auto list = db.listScenes();
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].place, "Old");  // the migration gives every scene its own place
    // v5 rebuilds the scenes table: the tags that point to it are kept, not cascaded away
    EXPECT_EQ(list[0].tags, std::vector<std::string>{"kept"});
    EXPECT_EQ(list[0].framePaths, std::vector<std::string>{"a.png"});
    EXPECT_EQ(db.scene(list[0].id).cell.keypointCount(), 6u);
    // v3: the calibrations table, empty, one row per parameters hash
    EXPECT_FALSE(db.calibration(7).has_value());
    db.storeCalibration(7, "{\"a\": 1}");
    db.storeCalibration(7, "{\"a\": 2}");
    db.storeCalibration(8, "{\"b\": 1}");
    EXPECT_EQ(db.calibration(7).value(), "{\"a\": 2}");
    EXPECT_EQ(db.calibration(8).value(), "{\"b\": 1}");
}

// A child process imports scenes, one transaction each; the parent kills it
// with SIGKILL mid-batch. The database must open, pass its integrity check,
// and hold only complete scenes: the first k of the batch, none half written.
TEST(ReferenceDatabase, KillDuringBatchImportLosesNothingCommitted) {
    TempDir dir;
    const auto path = dir / "import.srsdb";
    { auto db = srs::ReferenceDatabase::create(path); }
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        try {
            auto db = srs::ReferenceDatabase::open(path);
            for (int i = 0; i < 100000; ++i)
                db.addScene(randomScene("scene" + std::to_string(i), 50, i));
        } catch (...) {
        }
        ::_exit(0);
    }
    // wait until a few scenes are committed, then kill without warning
    std::size_t seen = 0;
    for (int attempt = 0; attempt < 600 && seen < 5; ++attempt) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        sqlite3* raw = nullptr;
        if (sqlite3_open_v2(path.string().c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) ==
            SQLITE_OK) {
            sqlite3_busy_timeout(raw, 1000);
            sqlite3_stmt* s = nullptr;
            if (sqlite3_prepare_v2(raw, "SELECT COUNT(*) FROM scenes", -1, &s, nullptr) ==
                    SQLITE_OK &&
                sqlite3_step(s) == SQLITE_ROW)
                seen = static_cast<std::size_t>(sqlite3_column_int64(s, 0));
            sqlite3_finalize(s);
        }
        sqlite3_close(raw);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(37));  // land somewhere inside a write
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the importer finished before it was killed";
    ASSERT_GE(seen, 5u);

    auto db = srs::ReferenceDatabase::open(path);  // quick_check inside
    const auto list = db.listScenes();
    ASSERT_GE(list.size(), seen);
    for (std::size_t i = 0; i < list.size(); ++i) {
        EXPECT_EQ(list[i].name, "scene" + std::to_string(i));  // a prefix of the batch
        const auto record = db.scene(list[i].id);              // checksum of the cell verified
        EXPECT_TRUE(srs::identical(
            record.cell, randomScene(list[i].name, 50, static_cast<std::uint64_t>(i)).cell));
        EXPECT_EQ(list[i].tags,
                  std::vector<std::string>{"indoor"});  // tags in the same transaction
    }
}

// Issue 19: tampered rows are named, never "stoull"; a damaged Scene cell is left
// out of a query, named, instead of failing every query of the database.
// A schema version in the header that srs never writes: negative (what
// fuzz_database found: it indexed the migrations) or newer than this build.
TEST(ReferenceDatabase, ASchemaVersionSrsNeverWroteIsNamed) {
    TempDir dir;
    const auto path = dir / "v.srsdb";
    { auto db = srs::ReferenceDatabase::create(path); }
    for (const int version : {-158, srs::kDatabaseSchemaVersion + 1}) {
        sqlite3* raw = nullptr;
        ASSERT_EQ(sqlite3_open(path.string().c_str(), &raw), SQLITE_OK);
        const std::string sql = "PRAGMA user_version = " + std::to_string(version);
        ASSERT_EQ(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
        sqlite3_close(raw);
        try {
            (void)srs::ReferenceDatabase::open(path);
            ADD_FAILURE() << "schema version " << version << " was opened";
        } catch (const srs::Error& e) {
            EXPECT_EQ(e.kind(), srs::ErrorKind::Corrupt);
            EXPECT_NE(
                std::string(e.what()).find("v.srsdb: schema version " + std::to_string(version)),
                std::string::npos)
                << e.what();
        }
    }
}

TEST(ReferenceDatabase, TamperedRowsAreNamedAndADamagedCellIsLeftOut) {
    TempDir dir;
    const auto path = dir / "t.srsdb";
    {
        auto db = srs::ReferenceDatabase::create(path);
        db.addScene(randomScene("good", 5, 1));
        db.addScene(randomScene("bad", 5, 2));
        db.addScene(randomScene("hash", 5, 3));
    }
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.string().c_str(), &raw), SQLITE_OK);
    // flip a byte inside "bad"'s cell (the checksum catches it)
    ASSERT_EQ(sqlite3_exec(raw,
                           "UPDATE scenes SET cell = substr(cell, 1, 40) || x'ff' || "
                           "substr(cell, 42) WHERE name = 'bad'",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "UPDATE scenes SET parameters_hash = 'zz' WHERE name = 'hash'",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
    auto db = srs::ReferenceDatabase::open(path);
    try {
        (void)db.listScenes();
        ADD_FAILURE() << "a damaged hash was read";
    } catch (const srs::Error& e) {
        EXPECT_EQ(e.kind(), srs::ErrorKind::Corrupt);
        EXPECT_NE(std::string(e.what()).find("\"hash\") has a damaged parameters hash"),
                  std::string::npos)
            << e.what();
    }
    {  // repair the hash: now only the cell is damaged
        sqlite3* again = nullptr;
        ASSERT_EQ(sqlite3_open(path.string().c_str(), &again), SQLITE_OK);
        sqlite3_exec(again,
                     "UPDATE scenes SET parameters_hash = '000000000000002a' WHERE name = 'hash'",
                     nullptr, nullptr, nullptr);
        sqlite3_close(again);
    }
    EXPECT_THROW((void)srs::loadReferences(db), srs::Error);
    std::vector<std::string> skipped;
    const auto refs = srs::loadReferences(db, &skipped);
    ASSERT_EQ(refs.size(), 2u);
    EXPECT_EQ(refs[0].id, "good");
    EXPECT_EQ(refs[1].id, "hash");
    ASSERT_EQ(skipped.size(), 1u);
    EXPECT_NE(skipped[0].find("(\"bad\") is damaged and left out"), std::string::npos)
        << skipped[0];
}

// Issue 16: undoing a removal restores the scene with its id and creation time.
TEST(ReferenceDatabase, ARemovedSceneComesBackWithItsIdAndCreationTime) {
    TempDir dir;
    auto db = srs::ReferenceDatabase::create(dir / "u.srsdb");
    (void)db.addScene(randomScene("a", 3, 1));
    const auto b = db.addScene(randomScene("b", 3, 2));
    (void)db.addScene(randomScene("c", 3, 3));
    const auto record = db.scene(b);
    db.removeScene(b);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // another second of "now"
    const auto d = db.addScene(randomScene("d", 3, 4));
    EXPECT_NE(d, b);
    const auto back = db.addScene(srs::newSceneOf(record));
    EXPECT_EQ(back, b);
    const auto again = db.scene(back);
    EXPECT_EQ(again.summary.created, record.summary.created);
    EXPECT_EQ(again.summary.name, "b");
    EXPECT_TRUE(srs::identical(again.cell, record.cell));
    // a fresh scene never takes an old id
    const auto e = db.addScene(randomScene("e", 3, 5));
    EXPECT_GT(e, d);
}

// Issue 19: four processes add scenes to one database at the same time. Each
// write waits for the others (the busy timeout), so every scene is committed
// and the file stays whole.
TEST(ReferenceDatabase, ConcurrentWritersInSeveralProcessesAllCommit) {
    TempDir dir;
    const auto path = dir / "shared.srsdb";
    { auto db = srs::ReferenceDatabase::create(path); }
    constexpr int kWriters = 4, kScenesEach = 6;
    const auto codes = exitCodesOfProcesses(kWriters, [&](int w) {
        auto db = srs::ReferenceDatabase::open(path);
        for (int i = 0; i < kScenesEach; ++i)
            db.addScene(randomScene("w" + std::to_string(w) + "_" + std::to_string(i), 200,
                                    static_cast<std::uint64_t>(w * 100 + i)));
        return 0;
    });
    for (const int code : codes)
        EXPECT_EQ(code, 0) << "a writer failed (its message is on stderr)";
    auto db = srs::ReferenceDatabase::open(path);  // runs quick_check
    EXPECT_EQ(db.listScenes().size(), static_cast<std::size_t>(kWriters * kScenesEach));
}

// Issue 19: `srs query` in two processes on one database failed now and then
// with "locked by another process" at once: the opening reads (application id,
// quick_check) ran before the busy timeout was set, so a connection that met
// another one closing (its WAL checkpoint) gave up without waiting. Readers that
// open and close the database over and over, beside a writer, all succeed.
TEST(ReferenceDatabase, ReadersOpeningBesideOthersNeverFailLocked) {
    TempDir dir;
    const auto path = dir / "readers.srsdb";
    {
        auto db = srs::ReferenceDatabase::create(path);
        db.addScene(randomScene("first", 50, 1));
    }
    constexpr int kProcesses = 4, kRounds = 60;
    const auto codes = exitCodesOfProcesses(kProcesses, [&](int w) {
        int code = 0;
        for (int i = 0; i < kRounds; ++i) {
            auto db = srs::ReferenceDatabase::open(path);
            if (w == 0 && i % 10 == 0)  // one of them writes now and then
                db.addScene(
                    randomScene("w" + std::to_string(i), 50, static_cast<std::uint64_t>(100 + i)));
            if (db.listScenes().empty())
                code = 2;
        }
        return code;
    });
    for (const int code : codes)
        EXPECT_EQ(code, 0) << "a reader failed (its message is on stderr)";
    auto db = srs::ReferenceDatabase::open(path);
    EXPECT_EQ(db.listScenes().size(), 1u + kRounds / 10);
}

// A write lock another process holds longer than the busy timeout is named as
// such (before: 'database is locked in "BEGIN IMMEDIATE"'), and nothing is lost.
TEST(ReferenceDatabase, AWriteLockHeldElsewhereIsNamedAfterTheWait) {
    TempDir dir;
    const auto path = dir / "locked.srsdb";
    {
        auto db = srs::ReferenceDatabase::create(path);
        db.addScene(randomScene("first", 20, 1));
    }
    sqlite3* holder = nullptr;
    ASSERT_EQ(sqlite3_open(path.string().c_str(), &holder), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(holder, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
    auto db = srs::ReferenceDatabase::open(path);
    const auto start = std::chrono::steady_clock::now();
    try {
        db.addScene(randomScene("second", 20, 2));
        FAIL() << "written past another connection's write lock";
    } catch (const srs::Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("locked by another process"), std::string::npos) << m;
        EXPECT_NE(m.find(path.string()), std::string::npos) << m;
    }
    EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(4500))
        << "gave up before the busy timeout";
    sqlite3_exec(holder, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_close(holder);
    db.addScene(randomScene("second", 20, 2));  // free again: it goes through
    EXPECT_EQ(db.listScenes().size(), 2u);
}
