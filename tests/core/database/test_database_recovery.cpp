// srs db check and srs db recover (database_recovery.hpp), issue 33: a damaged database
// is named for what is damaged, only read, and every scene that still reads back whole
// is written, identical, into a new database.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "../../support/random_scene.hpp"
#include "../../support/scratch_folder.hpp"
#include "srs/database/database_recovery.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/error.hpp"

namespace fs = std::filesystem;

namespace {

const srs::testing::ScratchFolder scratch("srs-recovery-test-");

/// About 150 kB of Scene cell, its own tags and notes.
srs::NewScene bigScene(const std::string& name, std::uint64_t seed) {
    srs::NewScene s = srs::testing::randomScene(name, 200, seed);
    s.tags = {"t_" + name};
    s.notes = "notes of " + name;
    return s;
}

std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr int kScenes = 8;

/// A closed database of kScenes big scenes (about 150 kB of Scene cell each).
fs::path makeDatabase(const std::string& name) {
    const fs::path file = scratch.path() / name;
    fs::remove(file);
    auto db = srs::ReferenceDatabase::create(file);
    for (int i = 0; i < kScenes; ++i)
        db.addScene(bigScene("s" + std::to_string(i), 100 + i));
    return file;  // closed: the WAL checkpointed into the file
}

/// Writes 3000 random bytes into page `page` (4096-byte pages) from byte `from` on: from 0,
/// an overflow page's link to the next one too (what integrity_check sees); from 100, only
/// the content of a Scene cell (what only the cell's stored hash sees).
void damagePage(const fs::path& file, std::size_t page, std::size_t from) {
    std::fstream f(file, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(static_cast<std::streamoff>(page * 4096 + from));
    std::mt19937 rng(7);
    for (int i = 0; i < 3000; ++i)
        f.put(static_cast<char>(rng()));
}

}  // namespace

TEST(DatabaseRecovery, AWholeDatabaseIsSaidToBeWhole) {
    const fs::path file = makeDatabase("whole.srsdb");
    const auto c = srs::checkDatabase(file);
    EXPECT_TRUE(c.whole);
    EXPECT_EQ(c.scenes, std::size_t(kScenes));
    EXPECT_TRUE(c.integrity.empty());
    EXPECT_TRUE(c.damagedScenes.empty());
}

TEST(DatabaseRecovery, ADamagedPageIsNamedAndEveryOtherSceneIsRecoveredIdentical) {
    const fs::path file = makeDatabase("damaged.srsdb");
    const auto pages = fs::file_size(file) / 4096;
    damagePage(file, pages * 3 / 5, 0);  // inside some scene's Scene cell (overflow pages)
    EXPECT_THROW((void)srs::ReferenceDatabase::open(file), srs::Error);  // quick_check
    const std::string before = bytesOf(file);

    const auto c = srs::checkDatabase(file);
    EXPECT_FALSE(c.whole);
    EXPECT_FALSE(c.integrity.empty());  // integrity_check's own words
    EXPECT_EQ(c.scenes, std::size_t(kScenes));
    ASSERT_GE(c.damagedScenes.size(), 1u);
    EXPECT_LE(c.damagedScenes.size(), 2u);  // one page of ~37 per cell: one or two scenes

    const fs::path out = scratch.path() / "recovered.srsdb";
    fs::remove(out);
    std::size_t calls = 0;
    const auto r = srs::recoverDatabase(file, out, [&](std::size_t, std::size_t) {
        ++calls;
        return true;
    });
    EXPECT_FALSE(r.cancelled);
    EXPECT_EQ(calls, std::size_t(kScenes));
    EXPECT_EQ(r.recovered.size() + r.lost.size(), std::size_t(kScenes));
    EXPECT_EQ(r.lost.size(), c.damagedScenes.size());
    std::set<std::int64_t> lost;  // by id: a row that cannot be read has no name either
    for (const auto& s : r.lost) {
        EXPECT_FALSE(s.why.empty());
        lost.insert(s.id);
    }
    EXPECT_EQ(bytesOf(file), before);  // the damaged file was only read

    auto recovered = srs::ReferenceDatabase::open(out);  // whole: its quick_check passes
    EXPECT_TRUE(srs::checkDatabase(out).whole);
    EXPECT_EQ(recovered.sceneCount(), r.recovered.size());
    for (int i = 0; i < kScenes; ++i) {
        const std::string name = "s" + std::to_string(i);
        const auto id = recovered.findScene(name);
        EXPECT_EQ(id.has_value(), lost.count(i + 1) == 0) << name;
        if (!id)
            continue;
        const auto original = bigScene(name, 100 + i);
        const auto record = recovered.scene(*id);
        EXPECT_TRUE(srs::identical(record.cell, original.cell)) << name;
        EXPECT_EQ(record.summary.tags, original.tags);
        EXPECT_EQ(record.summary.notes, original.notes);
        EXPECT_EQ(record.thumbnailPng, original.thumbnailPng);
        EXPECT_EQ(*id, i + 1);  // its id kept
    }
    EXPECT_THROW((void)srs::recoverDatabase(file, out), srs::Error);  // never overwrites
}

TEST(DatabaseRecovery, ACellDamagedInPlaceIsFoundByItsHash) {
    const fs::path file = makeDatabase("content.srsdb");
    damagePage(file, fs::file_size(file) / 4096 / 2, 100);
    const auto c = srs::checkDatabase(file);
    EXPECT_FALSE(c.whole);
    EXPECT_TRUE(c.integrity.empty());  // SQLite's structure is whole: only the bytes changed
    ASSERT_EQ(c.damagedScenes.size(), 1u);
    EXPECT_NE(c.damagedScenes[0].why.find("hash"), std::string::npos) << c.damagedScenes[0].why;
    const fs::path out = scratch.path() / "content_recovered.srsdb";
    fs::remove(out);
    const auto r = srs::recoverDatabase(file, out);
    EXPECT_EQ(r.recovered.size(), std::size_t(kScenes - 1));
    ASSERT_EQ(r.lost.size(), 1u);
    EXPECT_EQ(r.lost[0].name, c.damagedScenes[0].name);
}

TEST(DatabaseRecovery, ACancelLeavesNoHalfMadeCopy) {
    const fs::path file = makeDatabase("cancelled.srsdb");
    const fs::path out = scratch.path() / "cancelled_copy.srsdb";
    fs::remove(out);
    std::size_t calls = 0;
    const auto r = srs::recoverDatabase(file, out, [&](std::size_t done, std::size_t) {
        ++calls;
        return done < 3;  // stop after the third scene
    });
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(calls, 3u);
    EXPECT_TRUE(r.recovered.empty());
    for (const char* suffix : {"", "-wal", "-shm"})
        EXPECT_FALSE(fs::exists(out.string() + suffix)) << suffix;
}

TEST(DatabaseRecovery, AFileThatIsNoDatabaseIsNamed) {
    const fs::path file = scratch.path() / "not_a_database.srsdb";
    std::ofstream(file) << std::string(8192, 'x');
    const auto c = srs::checkDatabase(file);
    EXPECT_FALSE(c.whole);
    EXPECT_FALSE(c.unreadable.empty());
    EXPECT_THROW((void)srs::recoverDatabase(file, scratch.path() / "none.srsdb"), srs::Error);
    EXPECT_FALSE(fs::exists(scratch.path() / "none.srsdb"));
    EXPECT_THROW((void)srs::checkDatabase(scratch.path() / "missing.srsdb"), srs::Error);
}
