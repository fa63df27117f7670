// A connection's hold on its database (database_hold.hpp) and the registry of open
// database files (open_database_files.hpp), issue 33.
//
// The hazard, reproduced here in one process: a plain open() and close() of the .srsdb
// drops every POSIX lock the process holds on it (SQLite's too); another process's
// close then deletes the WAL this connection still writes to. The hold notices both,
// every write is refused instead of going into the deleted file, the broken connection
// closes without a checkpoint, and the database stays whole.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../../support/scratch_folder.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/error.hpp"
#include "srs/file_system.hpp"
#include "srs/open_database_files.hpp"

namespace fs = std::filesystem;

namespace {

const srs::testing::ScratchFolder scratch("srs-hold-test-");

srs::NewScene tinyScene(const std::string& name) {
    srs::NewScene s;
    s.name = name;
    s.framePaths = {"/data/" + name + ".png"};
    s.parametersJson = "{}";
    s.cell.frameSize = {64, 48};
    s.cell.parametersHash = 7;
    return s;
}

/// `srs args...` in a process of its own; its exit code.
int runCli(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    std::string program = SRS_CLI_PATH;
    argv.push_back(program.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t child = ::fork();
    if (child == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// What the Qt dialog did: open the file outside SQLite and close it.
void readOutsideSqlite(const fs::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    char head[16];
    ASSERT_EQ(::read(fd, head, sizeof head), 16);
    ::close(fd);
}

std::string integrityOf(const fs::path& file) {
    sqlite3* db = nullptr;
    std::string out;
    sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &s, nullptr);
    while (s && sqlite3_step(s) == SQLITE_ROW)
        out += reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
    sqlite3_close(db);
    return out;
}

fs::path freshDatabase(const std::string& name) {
    const fs::path file = scratch.path() / name;
    fs::remove(file);
    auto db = srs::ReferenceDatabase::create(file);
    db.addScene(tinyScene("a"));
    db.addScene(tinyScene("b"));
    return file;
}

}  // namespace

TEST(DatabaseHold, AHealthyConnectionHoldsItsFilesAndSeesItsLock) {
    const fs::path file = freshDatabase("healthy.srsdb");
    auto db = srs::ReferenceDatabase::open(file);
    EXPECT_EQ(db.holdProblem(), std::nullopt);
    EXPECT_TRUE(srs::DatabaseHold(file).seesLock());  // Linux shows the lock in /proc/locks
    db.renameScene(*db.findScene("a"), "a2");
    EXPECT_EQ(db.holdProblem(), std::nullopt);            // a write keeps it
    EXPECT_EQ(runCli({"db", "list", file.string()}), 0);  // another process reads and closes
    EXPECT_EQ(db.holdProblem(), std::nullopt);
    db.renameScene(*db.findScene("a2"), "a3");
    EXPECT_TRUE(db.findScene("a3"));
}

TEST(DatabaseHold, AReadOutsideSqliteBreaksTheHoldAndEveryWriteIsRefused) {
    const fs::path file = freshDatabase("broken.srsdb");
    {
        auto db = srs::ReferenceDatabase::open(file);
        readOutsideSqlite(file);
        const auto problem = db.holdProblem();
        ASSERT_TRUE(problem.has_value());
        EXPECT_NE(problem->find("lost its lock"), std::string::npos) << *problem;
        // another process reads and closes: believing itself the last, it deletes the WAL
        EXPECT_EQ(runCli({"db", "list", file.string()}), 0);
        EXPECT_FALSE(fs::exists(file.string() + "-wal"));
        // and writes: its own WAL, checkpointed and deleted as it closes
        EXPECT_EQ(runCli({"db", "tag", file.string(), "b", "outside"}), 0);
        const auto after = db.holdProblem();
        ASSERT_TRUE(after.has_value());
        EXPECT_NE(after->find("was deleted"), std::string::npos) << *after;
        try {
            db.renameScene(*db.findScene("a"), "lost");
            FAIL() << "a write into a deleted WAL was not refused";
        } catch (const srs::Error& e) {
            EXPECT_EQ(e.kind(), srs::ErrorKind::HoldLost);
            EXPECT_NE(std::string(e.what()).find("broke this process's hold"), std::string::npos)
                << e.what();
            EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        }
        EXPECT_THROW(db.setNotes(*db.findScene("b"), "x"), srs::Error);
        EXPECT_THROW(db.addScene(tinyScene("c")), srs::Error);
    }  // the broken connection closes without a checkpoint
    EXPECT_EQ(integrityOf(file), "ok");
    auto reopened = srs::ReferenceDatabase::open(file);
    EXPECT_EQ(reopened.holdProblem(), std::nullopt);  // a new opening holds it again
    EXPECT_TRUE(reopened.findScene("a"));
    EXPECT_FALSE(reopened.findScene("lost"));
    EXPECT_FALSE(reopened.findScene("c"));
    const auto b = reopened.sceneSummary(*reopened.findScene("b"));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->tags, std::vector<std::string>{"outside"});  // the other process's edit stays
    reopened.renameScene(*reopened.findScene("a"), "a_after");
    EXPECT_TRUE(reopened.findScene("a_after"));
}

TEST(DatabaseHold, AMovedOrReplacedFileIsNamed) {
    const fs::path file = freshDatabase("moved.srsdb");
    auto db = srs::ReferenceDatabase::open(file);
    const fs::path away = scratch.path() / "moved_away.srsdb";
    fs::rename(file, away);
    auto problem = db.holdProblem();
    ASSERT_TRUE(problem);
    EXPECT_NE(problem->find("moved or deleted"), std::string::npos) << *problem;
    EXPECT_THROW(db.renameScene(*db.findScene("a"), "x"), srs::Error);
    fs::copy_file(away, file);  // copied over: another file under the old name
    problem = db.holdProblem();
    ASSERT_TRUE(problem);
    EXPECT_NE(problem->find("replaced"), std::string::npos) << *problem;
    EXPECT_THROW(db.renameScene(*db.findScene("a"), "x"), srs::Error);
}

TEST(OpenDatabaseFiles, AnOpenDatabaseIsNeverReadOrWrittenAsAFile) {
    const fs::path file = freshDatabase("registered.srsdb");
    {
        auto db = srs::ReferenceDatabase::open(file);
        const std::vector<std::string> files = {file.string(), file.string() + "-wal",
                                                file.string() + "-shm"};
        for (const std::string& name : files) {
            if (!fs::exists(name))
                continue;
            try {
                srs::requireRegularFile(name, "an image");
                ADD_FAILURE() << name << " was taken for an image";
            } catch (const srs::Error& e) {
                EXPECT_NE(std::string(e.what()).find("is a file of the reference database"),
                          std::string::npos)
                    << e.what();
            }
        }
        // a hard link is the same file
        const fs::path link = scratch.path() / "link_to_registered";
        fs::remove(link);
        fs::create_hard_link(file, link);
        EXPECT_THROW(srs::requireRegularFile(link, "a manifest"), srs::Error);
        EXPECT_THROW(srs::requireNotDatabaseTarget(link), srs::Error);
        EXPECT_EQ(db.holdProblem(), std::nullopt);  // the checks opened nothing
    }
    // closed: an ordinary file again for a reader; a writer still refuses its name
    EXPECT_NO_THROW(srs::requireRegularFile(file, "an image"));
    EXPECT_THROW(srs::requireNotDatabaseTarget(file), srs::Error);
    EXPECT_THROW(srs::requireNotDatabaseTarget(scratch.path() / "x.srsdb-wal"), srs::Error);
    EXPECT_NO_THROW(srs::requireNotDatabaseTarget(scratch.path() / "report.html"));
}
