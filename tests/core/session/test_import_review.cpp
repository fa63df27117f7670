// The import review's controllers (srs/session/import_review.hpp), Qt-free, on
// the Oxford graffiti photos: graf3 is graf1's planar wall seen 30 degrees further
// round (Mikolajczyk et al. 2005), box is another scene. So graf3 must be caught
// as graf1's place, whether graf1 is in the database or earlier in the same import,
// and box must be a new place. Progress never goes back, and a cancel stops
// before the next unit of work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../../support/scratch_folder.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/error.hpp"
#include "srs/session/import_review.hpp"

namespace fs = std::filesystem;

namespace {

fs::path sample(const char* name) {
    return fs::path(SRS_OPENCV_SAMPLES) / name;
}

bool haveSamples() {
    return fs::exists(sample("graf1.png")) && fs::exists(sample("graf3.png")) &&
           fs::exists(sample("box.png"));
}

// This program's own folder, removed at exit.
const fs::path& scratch() {
    static const srs::testing::ScratchFolder folder("srs-session-");
    return folder.path();
}

fs::path freshDatabase(const std::string& name) {
    const auto file = scratch() / name;
    for (const char* suffix : {"", "-wal", "-shm"})
        fs::remove(file.string() + suffix);
    (void)srs::ReferenceDatabase::create(file);
    return file;
}

srs::ImportItem item(const char* name, const char* file) {
    return {name, {}, {sample(file)}, {}};
}

struct StepLog {
    std::vector<int> done;
    std::vector<int> totals;
    int stopAt = -1;  ///< return false when done reaches this
    srs::JobStep step() {
        return [this](int d, int total, const std::string&) {
            done.push_back(d);
            totals.push_back(total);
            return d != stopAt;
        };
    }
};

void expectMonotone(const StepLog& log) {
    for (std::size_t i = 1; i < log.done.size(); ++i)
        EXPECT_LE(log.done[i - 1], log.done[i]) << "progress went back at call " << i;
    for (const int t : log.totals)
        EXPECT_EQ(t, log.totals.front());
}

}  // namespace

TEST(ImportReview, AnImportCatchesItsOwnSecondViewOfAPlace) {
    if (!haveSamples())
        GTEST_SKIP() << "opencv-doc samples are not installed";
    StepLog log;
    const srs::ImportExaminer examiner(nullptr, srs::Parameters{});  // an empty database
    const auto c = examiner.run(
        {item("graf1", "graf1.png"), item("graf3", "graf3.png"), item("box", "box.png")},
        log.step());
    ASSERT_EQ(c.size(), 3u);
    EXPECT_FALSE(c[0].matchesExisting);
    EXPECT_TRUE(c[0].add);
    EXPECT_EQ(c[0].verdict(), "new place (nothing to compare with)");
    EXPECT_TRUE(c[1].matchesExisting);
    EXPECT_FALSE(c[1].add);  // the user decides
    EXPECT_EQ(c[1].matchedReference, "graf1");
    EXPECT_EQ(c[1].matchedCandidate, 0);
    EXPECT_EQ(c[1].matchedIndex, -1);
    ASSERT_TRUE(c[1].comparison.has_value());
    EXPECT_NE(c[1].verdict().find("matches graf1 (earlier in this import): ACCEPT"),
              std::string::npos)
        << c[1].verdict();
    // box is compared with graf1 only: graf3 is not to be added, so not a reference
    EXPECT_FALSE(c[2].matchesExisting);
    EXPECT_EQ(c[2].trace.pi.size(), 1u);
    EXPECT_EQ(c[2].verdict().rfind("new place: REJECT", 0), 0u) << c[2].verdict();
    // one call per item and one at the end, (total, total)
    EXPECT_EQ(log.done, (std::vector<int>{0, 1, 2, 3}));
    expectMonotone(log);
}

TEST(ImportReview, ASceneOfTheDatabaseIsFoundByItsIndex) {
    if (!haveSamples())
        GTEST_SKIP() << "opencv-doc samples are not installed";
    const auto file = freshDatabase("existing.srsdb");
    auto db = srs::ReferenceDatabase::open(file);
    {
        const srs::ImportExaminer first(nullptr, srs::Parameters{});
        const auto seeded = first.run({item("box", "box.png"), item("graf1", "graf1.png")});
        EXPECT_EQ(srs::ImportCommitter(file).run(seeded).size(), 2u);
    }
    const srs::DatabaseImportReferences references(db);
    EXPECT_EQ(references.sceneNames(), (std::vector<std::string>{"box", "graf1"}));
    // a new "graf1" gets another name; both views are caught as the database's graf1
    const auto c =
        srs::ImportExaminer(&references, srs::Parameters{}).run({item("graf1", "graf3.png")});
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].name, "graf1-2");
    EXPECT_TRUE(c[0].matchesExisting);
    EXPECT_EQ(c[0].matchedIndex, 1);
    EXPECT_EQ(c[0].matchedReference, "graf1");
    EXPECT_EQ(c[0].trace.pi.size(), 2u);
    EXPECT_NE(c[0].verdict().find("(in the database)"), std::string::npos);
}

TEST(ImportReview, ACancelStopsBeforeTheNextItemAndCommitsNothingHalfWritten) {
    if (!haveSamples())
        GTEST_SKIP() << "opencv-doc samples are not installed";
    StepLog examineLog;
    examineLog.stopAt = 1;
    const auto examined =
        srs::ImportExaminer(nullptr, srs::Parameters{})
            .run({item("graf1", "graf1.png"), item("box", "box.png"), item("graf3", "graf3.png")},
                 examineLog.step());
    ASSERT_EQ(examined.size(), 1u);  // the first item only
    EXPECT_EQ(examineLog.done, (std::vector<int>{0, 1}));

    const auto all = srs::ImportExaminer(nullptr, srs::Parameters{})
                         .run({item("graf1", "graf1.png"), item("box", "box.png")});
    const auto file = freshDatabase("cancel.srsdb");
    StepLog commitLog;
    commitLog.stopAt = 1;
    std::vector<std::string> committed;
    const auto ids = srs::ImportCommitter(file).run(
        all, commitLog.step(),
        [&](const std::string& name, std::int64_t) { committed.push_back(name); });
    EXPECT_EQ(ids.size(), 1u);
    EXPECT_EQ(committed, (std::vector<std::string>{"graf1"}));
    expectMonotone(commitLog);
    const auto db = srs::ReferenceDatabase::open(file);
    ASSERT_EQ(db.sceneCount(), 1u);
    EXPECT_EQ(db.listScenes().front().name, "graf1");
}

TEST(ImportReview, AnItemThatCannotBeEncodedIsNamedAndNeverAdded) {
    if (!haveSamples())
        GTEST_SKIP() << "opencv-doc samples are not installed";
    const auto c =
        srs::ImportExaminer(nullptr, srs::Parameters{})
            .run({{"ghost", {}, {"/nonexistent/ghost.png"}, {}}, item("box", "box.png")});
    ASSERT_EQ(c.size(), 2u);
    EXPECT_FALSE(c[0].add);
    EXPECT_NE(c[0].error.find("/nonexistent/ghost.png"), std::string::npos) << c[0].error;
    EXPECT_EQ(c[0].verdict().rfind("not encoded: ", 0), 0u);
    EXPECT_TRUE(c[1].add);
    const auto file = freshDatabase("errors.srsdb");
    EXPECT_EQ(srs::ImportCommitter(file).run(c).size(), 1u);
    EXPECT_THROW((void)srs::ImportCommitter(scratch() / "absent.srsdb").run(c), srs::Error);
}
