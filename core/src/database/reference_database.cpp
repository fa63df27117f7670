#include "srs/database/reference_database.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <nlohmann/json.hpp>

#include "../scene/fnv1a.hpp"
#include "database_format.hpp"
#include "srs/database/database_parameters.hpp"
#include "srs/database/vlad_vocabulary.hpp"
#include "srs/error.hpp"
#include "srs/scene/scene_cell_file.hpp"

namespace srs {

namespace {

using detail::kApplicationId;

// Schema history. Each entry migrates version i to i + 1 inside one transaction.
// v1: scenes, tags. v2: places (several snapshots per place, sec 7.1.4).
// v3: decision calibrations (decision_calibration.hpp), one per calibrationHash.
// v4: the shortlist index (vlad_vocabulary.hpp): one vocabulary, one vector per scene.
// v5: the scenes table rebuilt with the summary columns before the thumbnail and the
//     Scene cell (place came last, after the cell, so that listing the scenes read every
//     cell's overflow pages: 0.85 s at 10,000 scenes).
// v6: each shortlist vector names the scene it was made from (scene_key, sceneKeyOf: a
//     hash of the scene's id, creation time, parameters hash, keypoint count, depth and
//     the FNV-1a hash of its Scene cell's bytes, kept in cell_hashes, a table of its own so
//     that reading it never walks a cell's overflow pages), so that a vector copied in
//     from another database is recomputed, never trusted. The vectors of older schemas
//     have no key and are recomputed once; their scenes' cell hash is empty until written.
// v7: the database's own parameters (database_parameters, one row): those its scenes are
//     encoded with, the base of every command on it (database_parameters.hpp). A database
//     of an older schema takes its first scene's.
const char* const kMigrations[] = {
    // 0 -> 1
    "CREATE TABLE scenes ("
    "  id INTEGER PRIMARY KEY,"
    "  name TEXT NOT NULL UNIQUE,"
    "  created TEXT NOT NULL,"
    "  frames TEXT NOT NULL,"
    "  thumbnail BLOB,"
    "  notes TEXT NOT NULL DEFAULT '',"
    "  parameters TEXT NOT NULL,"
    "  parameters_hash TEXT NOT NULL,"
    "  keypoints INTEGER NOT NULL,"
    "  has_depth INTEGER NOT NULL,"
    "  cell BLOB NOT NULL);"
    "CREATE TABLE tags ("
    "  scene_id INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,"
    "  tag TEXT NOT NULL,"
    "  PRIMARY KEY (scene_id, tag));",
    // 1 -> 2
    "ALTER TABLE scenes ADD COLUMN place TEXT NOT NULL DEFAULT '';"
    "UPDATE scenes SET place = name WHERE place = '';",
    // 2 -> 3
    "CREATE TABLE calibrations ("
    "  parameters_hash TEXT PRIMARY KEY,"
    "  made TEXT NOT NULL,"
    "  json TEXT NOT NULL);",
    // 3 -> 4
    "CREATE TABLE shortlist_vocabulary ("
    "  id INTEGER PRIMARY KEY CHECK (id = 1),"
    "  hash TEXT NOT NULL,"
    "  made TEXT NOT NULL,"
    "  trained_on INTEGER NOT NULL,"
    "  vocabulary BLOB NOT NULL);"
    "CREATE TABLE shortlist_vectors ("
    "  scene_id INTEGER PRIMARY KEY REFERENCES scenes(id) ON DELETE CASCADE,"
    "  vocabulary_hash TEXT NOT NULL,"
    "  vector BLOB NOT NULL);",
    // 4 -> 5 (run with foreign keys off: the SQLite "12 steps" of a table rebuild)
    "CREATE TABLE scenes_v5 ("
    "  id INTEGER PRIMARY KEY,"
    "  name TEXT NOT NULL UNIQUE,"
    "  place TEXT NOT NULL DEFAULT '',"
    "  created TEXT NOT NULL,"
    "  frames TEXT NOT NULL,"
    "  notes TEXT NOT NULL DEFAULT '',"
    "  parameters_hash TEXT NOT NULL,"
    "  keypoints INTEGER NOT NULL,"
    "  has_depth INTEGER NOT NULL,"
    "  parameters TEXT NOT NULL,"
    "  thumbnail BLOB,"
    "  cell BLOB NOT NULL);"
    "INSERT INTO scenes_v5(id, name, place, created, frames, notes, parameters_hash, keypoints,"
    "  has_depth, parameters, thumbnail, cell)"
    "  SELECT id, name, place, created, frames, notes, parameters_hash, keypoints, has_depth,"
    "  parameters, thumbnail, cell FROM scenes;"
    "DROP TABLE scenes;"
    "ALTER TABLE scenes_v5 RENAME TO scenes;",
    // 5 -> 6
    "ALTER TABLE shortlist_vectors ADD COLUMN scene_key TEXT NOT NULL DEFAULT '';"
    "CREATE TABLE cell_hashes ("
    "  scene_id INTEGER PRIMARY KEY REFERENCES scenes(id) ON DELETE CASCADE,"
    "  hash TEXT NOT NULL);",
    // 6 -> 7
    "CREATE TABLE database_parameters ("
    "  id INTEGER PRIMARY KEY CHECK (id = 1),"
    "  json TEXT NOT NULL,"
    "  encoding_hash TEXT NOT NULL,"
    "  profile TEXT NOT NULL,"
    "  made TEXT NOT NULL);"
    "INSERT INTO database_parameters(id, json, encoding_hash, profile, made)"
    "  SELECT 1, parameters, parameters_hash,"
    "  'the encoding of its first scene, \"' || name || '\"', created"
    "  FROM scenes ORDER BY id LIMIT 1;",
};
/// Migrations that rebuild a table another one references: run with foreign keys off.
constexpr bool kRebuildsTable[] = {false, false, false, false, true, false, false};
static_assert(sizeof(kRebuildsTable) / sizeof(kRebuildsTable[0]) == kDatabaseSchemaVersion);
static_assert(sizeof(kMigrations) / sizeof(kMigrations[0]) == kDatabaseSchemaVersion);

/// How long a writer waits for another one (sqlite3_busy_timeout), in ms.
constexpr int kBusyTimeoutMs = 5000;

/// The message of a lock held by someone else, after waiting kBusyTimeoutMs.
std::string lockedMessage(const std::filesystem::path& file) {
    return file.string() + ": the database is locked by another process (another srs, or the " +
           "studio, is writing to it; waited " + std::to_string(kBusyTimeoutMs / 1000) +
           " s): try again when it has finished";
}

bool isBusy(int rc) {
    return (rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED;
}

/// When the last error of `db` is a write that found no room (the disk full, or a
/// file-size limit such as ulimit -f): what to say of it; empty otherwise.
std::string noRoomMessage(sqlite3* db, const std::filesystem::path& file) {
    if (!db)
        return {};
    const int code = sqlite3_extended_errcode(db) & 0xff;
    const int error = sqlite3_system_errno(db);
    if (code != SQLITE_FULL && !(code == SQLITE_IOERR && (error == ENOSPC || error == EFBIG)))
        return {};
    return file.string() + ": no room to write (" +
           (error == EFBIG ? std::string("the file-size limit was reached: ulimit -f")
                           : std::string("the disk is full")) +
           "); nothing was changed: the database is as it was before";
}

[[noreturn]] void fail(sqlite3* db, const std::filesystem::path& file, const std::string& what,
                       ErrorKind kind = ErrorKind::Io) {
    if (db && isBusy(sqlite3_extended_errcode(db)))
        throw Error(ErrorKind::Io, lockedMessage(file));
    if (const std::string noRoom = noRoomMessage(db, file); !noRoom.empty())
        throw Error(ErrorKind::Io, noRoom);
    throw Error(kind, file.string() + ": " + what +
                          (db ? std::string(" (") + sqlite3_errmsg(db) + ")" : ""));
}

class Statement {
  public:
    Statement(sqlite3* db, const std::filesystem::path& file, const char* sql)
        : db_(db), file_(file) {
        if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
            fail(db, file, std::string("cannot prepare \"") + sql + "\"");
    }
    ~Statement() { sqlite3_finalize(stmt_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int i, std::int64_t v) {
        check(sqlite3_bind_int64(stmt_, i, v));
        return *this;
    }
    Statement& bind(int i, const std::string& v) {
        check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
        return *this;
    }
    Statement& bindNull(int i) {
        check(sqlite3_bind_null(stmt_, i));
        return *this;
    }
    Statement& bindBlob(int i, const void* data, std::size_t n) {
        check(sqlite3_bind_blob64(stmt_, i, data, n, SQLITE_TRANSIENT));
        return *this;
    }
    /// true while a row is available
    bool step() {
        const int rc = sqlite3_step(stmt_);
        if (rc == SQLITE_ROW)
            return true;
        if (rc == SQLITE_DONE)
            return false;
        if (rc == SQLITE_CONSTRAINT)
            fail(db_, file_, "constraint violated", ErrorKind::BadInput);
        fail(db_, file_, "query failed",
             rc == SQLITE_CORRUPT || rc == SQLITE_NOTADB ? ErrorKind::Corrupt : ErrorKind::Io);
    }
    std::int64_t integer(int c) const { return sqlite3_column_int64(stmt_, c); }
    std::string text(int c) const {
        const auto* p = sqlite3_column_text(stmt_, c);
        return p ? std::string(reinterpret_cast<const char*>(p),
                               static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c)))
                 : std::string();
    }
    [[nodiscard]] sqlite3_stmt* raw() const { return stmt_; }
    std::string blob(int c) const {
        const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt_, c));
        return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c)))
                 : std::string();
    }

  private:
    void check(int rc) {
        if (rc != SQLITE_OK)
            fail(db_, file_, "cannot bind a value");
    }
    sqlite3* db_;
    const std::filesystem::path& file_;
    sqlite3_stmt* stmt_ = nullptr;
};

void exec(sqlite3* db, const std::filesystem::path& file, const char* sql) {
    char* message = nullptr;
    if (const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &message); rc != SQLITE_OK) {
        const std::string m = message ? message : "unknown error";
        sqlite3_free(message);
        if (isBusy(rc))
            throw Error(ErrorKind::Io, lockedMessage(file));
        if (const std::string noRoom = noRoomMessage(db, file); !noRoom.empty())
            throw Error(ErrorKind::Io, noRoom);
        throw Error(ErrorKind::Io, file.string() + ": " + m + " in \"" + sql + "\"");
    }
}

[[noreturn]] void holdLost(const std::filesystem::path& file, const std::string& problem) {
    throw Error(ErrorKind::HoldLost, file.string() + ": another program " +
                                         std::string(kHoldLostWords) + " (" + problem +
                                         "); the change was not written: reopen the database");
}

/// BEGIN IMMEDIATE ... COMMIT, rolled back when the scope is left by an exception. With a
/// hold, it is checked once the write lock is taken: a write never goes into a WAL that
/// another process deleted, or that it will delete because this one's lock is gone.
class Transaction {
  public:
    Transaction(sqlite3* db, const std::filesystem::path& file, const DatabaseHold* hold = nullptr)
        : db_(db), file_(file) {
        exec(db, file, "BEGIN IMMEDIATE");
        if (hold)
            if (const auto problem = hold->problem()) {
                // a constructor that throws runs no destructor: roll back here
                sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
                holdLost(file, *problem);
            }
    }
    void commit() {
        exec(db_, file_, "COMMIT");
        done_ = true;
    }
    ~Transaction() {
        if (!done_)
            sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

  private:
    sqlite3* db_;
    const std::filesystem::path& file_;
    bool done_ = false;
};

int pragmaInt(sqlite3* db, const std::filesystem::path& file, const char* sql) {
    Statement s(db, file, sql);
    return s.step() ? static_cast<int>(s.integer(0)) : 0;
}

std::string nowIso8601() {
    const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return b;
}

using detail::cellHashOf;
using detail::hashHex;

void configure(sqlite3* db, const std::filesystem::path& file) {
    sqlite3_busy_timeout(db, kBusyTimeoutMs);
    exec(db, file, "PRAGMA foreign_keys = ON");
    exec(db, file, "PRAGMA journal_mode = WAL");
    exec(db, file, "PRAGMA synchronous = NORMAL");
}

void migrate(sqlite3* db, const std::filesystem::path& file, int from) {
    for (int v = from; v < kDatabaseSchemaVersion; ++v) {
        // a rebuild must not cascade the DROP of the old table to tags and vectors;
        // foreign keys can only be switched outside a transaction
        struct ForeignKeysOff {
            sqlite3* db;
            bool on;
            ~ForeignKeysOff() {
                if (on)
                    sqlite3_exec(db, "PRAGMA foreign_keys = ON", nullptr, nullptr, nullptr);
            }
        } keys{db, kRebuildsTable[v]};
        if (keys.on)
            exec(db, file, "PRAGMA foreign_keys = OFF");
        Transaction t(db, file);
        exec(db, file, kMigrations[v]);
        if (keys.on) {
            Statement check(db, file, "PRAGMA foreign_key_check");
            if (check.step())
                throw Error(ErrorKind::Corrupt,
                            file.string() +
                                ": a scene's tags or vector point to no scene; the "
                                "migration to schema " +
                                std::to_string(v + 1) + " was not made");
        }
        exec(db, file, ("PRAGMA user_version = " + std::to_string(v + 1)).c_str());
        t.commit();
    }
}

/// The database's parameters row (schema 7), if any. A tampered hash is named.
std::optional<StoredParameters> readStoredParameters(sqlite3* db,
                                                     const std::filesystem::path& file) {
    Statement s(db, file,
                "SELECT json, encoding_hash, profile, made FROM database_parameters WHERE id = 1");
    if (!s.step())
        return std::nullopt;
    StoredParameters p;
    p.json = s.text(0);
    const auto hash = detail::hashFromHex(s.text(1));
    if (!hash)
        throw Error(ErrorKind::Corrupt,
                    file.string() + ": the database's parameters have a damaged encoding hash");
    p.encodingHash = *hash;
    p.profile = s.text(2);
    p.made = s.text(3);
    return p;
}

/// Inside a write transaction: refuses `hash` when the database's parameters encode
/// otherwise, or stores the scene's as the database's when it has none.
void keepOneEncoding(sqlite3* db, const std::filesystem::path& file, std::uint64_t hash,
                     const std::string& json, const std::string& sceneName) {
    const auto stored = readStoredParameters(db, file);
    if (!stored) {
        Statement s(db, file,
                    "INSERT INTO database_parameters(id, json, encoding_hash, profile, made) "
                    "VALUES (1,?,?,?,?)");
        s.bind(1, json)
            .bind(2, hashHex(hash))
            .bind(3, "the encoding of its first scene, \"" + sceneName + "\"")
            .bind(4, nowIso8601());
        s.step();
        return;
    }
    if (stored->encodingHash != hash)
        throw Error(ErrorKind::BadInput,
                    file.string() + ": scene \"" + sceneName +
                        "\" is encoded otherwise than the database's scenes (" +
                        encodingDifferencesInWords(stored->json, json) +
                        "; the database's parameters: " + stored->profile +
                        "): a database never mixes encodings; encode it with the database's "
                        "parameters (leave those keys out of --params)");
}

std::vector<std::string> tagsOf(sqlite3* db, const std::filesystem::path& file, std::int64_t id) {
    Statement s(db, file, "SELECT tag FROM tags WHERE scene_id = ? ORDER BY tag");
    s.bind(1, id);
    std::vector<std::string> tags;
    while (s.step())
        tags.push_back(s.text(0));
    return tags;
}

void writeTags(sqlite3* db, const std::filesystem::path& file, std::int64_t id,
               const std::vector<std::string>& tags) {
    Statement del(db, file, "DELETE FROM tags WHERE scene_id = ?");
    del.bind(1, id);
    del.step();
    for (const auto& tag : tags) {
        if (tag.empty())
            continue;
        Statement ins(db, file, "INSERT OR IGNORE INTO tags(scene_id, tag) VALUES (?, ?)");
        ins.bind(1, id).bind(2, tag);
        ins.step();
    }
}

void requireChanged(sqlite3* db, const std::filesystem::path& file, std::int64_t id) {
    if (sqlite3_changes(db) == 0)
        throw Error(ErrorKind::BadInput,
                    file.string() + ": no scene with id " + std::to_string(id));
}

constexpr const char* kSummaryColumns =
    "SELECT id, name, place, created, frames, notes, parameters_hash, keypoints, has_depth FROM "
    "scenes";

SceneSummary summaryFrom(sqlite3* db, const std::filesystem::path& file, const Statement& s) {
    SceneSummary r;
    r.id = s.integer(0);
    r.name = s.text(1);
    r.place = s.text(2);
    r.created = s.text(3);
    try {
        for (const auto& f : nlohmann::json::parse(s.text(4)))
            r.framePaths.push_back(f.get<std::string>());
    } catch (const nlohmann::json::exception&) {
        throw Error(ErrorKind::Corrupt,
                    file.string() + ": scene " + std::to_string(r.id) + " has damaged frame paths");
    }
    r.notes = s.text(5);
    const auto hash = detail::hashFromHex(s.text(6));  // a tampered row is named
    if (!hash)
        throw Error(ErrorKind::Corrupt, file.string() + ": scene " + std::to_string(r.id) + " (\"" +
                                            r.name + "\") has a damaged parameters hash");
    r.parametersHash = *hash;
    r.keypoints = static_cast<std::size_t>(s.integer(7));
    r.hasDepth = s.integer(8) != 0;
    r.tags = tagsOf(db, file, r.id);
    return r;
}

/// The stored vocabulary's hash (16 hex digits), empty when there is none.
std::string storedVocabularyHash(sqlite3* db, const std::filesystem::path& file) {
    Statement s(db, file, "SELECT hash FROM shortlist_vocabulary WHERE id = 1");
    return s.step() ? s.text(0) : std::string();
}

/// The key a shortlist vector of scene row (id, created, parameters_hash, keypoints,
/// has_depth) and of its cell's hash carries: FNV-1a over the six, 16 hex digits.
std::string sceneKeyOf(std::int64_t id, const std::string& created,
                       const std::string& parametersHash, std::int64_t keypoints, bool hasDepth,
                       const std::string& cellHash) {
    detail::Fnv1a h;
    h.value(id);
    h.text(created);
    h.text(parametersHash);
    h.value(keypoints);
    h.value(hasDepth);
    h.text(cellHash);
    return hashHex(h.get());
}

void writeCellHash(sqlite3* db, const std::filesystem::path& file, std::int64_t id,
                   const std::string& bytes) {
    Statement s(db, file, "INSERT OR REPLACE INTO cell_hashes(scene_id, hash) VALUES (?,?)");
    s.bind(1, id).bind(2, cellHashOf(bytes));
    s.step();
}

/// The key of scene `id` as its row stands now (empty when there is no such scene).
std::string sceneKey(sqlite3* db, const std::filesystem::path& file, std::int64_t id) {
    Statement s(db, file,
                "SELECT s.created, s.parameters_hash, s.keypoints, s.has_depth, c.hash FROM "
                "scenes AS s LEFT JOIN cell_hashes AS c ON c.scene_id = s.id WHERE s.id = ?");
    s.bind(1, id);
    if (!s.step())
        return {};
    return sceneKeyOf(id, s.text(0), s.text(1), s.integer(2), s.integer(3) != 0, s.text(4));
}

/// Stores scene `id`'s vector; false (nothing stored) when there is no such scene.
bool writeShortlistVector(sqlite3* db, const std::filesystem::path& file, std::int64_t id,
                          const std::string& vocabularyHash, const std::vector<float>& vector) {
    const std::string key = sceneKey(db, file, id);
    if (key.empty())
        return false;
    Statement s(db, file,
                "INSERT OR REPLACE INTO shortlist_vectors(scene_id, vocabulary_hash, vector, "
                "scene_key) VALUES (?,?,?,?)");
    s.bind(1, id).bind(2, vocabularyHash).bindBlob(3, vector.data(), vector.size() * sizeof(float));
    s.bind(4, key);
    s.step();
    return true;
}

/// The vectors of the scenes that (still) exist; a removed scene's vector is skipped.
void writeVectorsOfExistingScenes(sqlite3* db, const std::filesystem::path& file,
                                  const std::string& vocabularyHash,
                                  const std::vector<ShortlistVector>& vectors) {
    for (const auto& v : vectors)
        (void)writeShortlistVector(db, file, v.sceneId, vocabularyHash, v.vector);
}

}  // namespace

void ReferenceDatabase::takeHold() {
    registration_ = std::make_unique<OpenDatabaseFile>(path_);
    Statement mode(db_.get(), path_, "PRAGMA journal_mode");
    const bool wal = mode.step() && mode.text(0) == "wal";
    hold_ = std::make_unique<DatabaseHold>(path_, wal);
}

std::optional<std::string> ReferenceDatabase::holdProblem() const {
    return hold_ ? hold_->problem() : std::nullopt;
}

void ReferenceDatabase::Closer::operator()(sqlite3* db) const {
    sqlite3_close_v2(db);
}

ReferenceDatabase::ReferenceDatabase(std::filesystem::path path, sqlite3* db)
    : path_(std::move(path)), db_(db) {}
ReferenceDatabase::ReferenceDatabase(ReferenceDatabase&&) noexcept = default;
ReferenceDatabase& ReferenceDatabase::operator=(ReferenceDatabase&& other) noexcept {
    if (this != &other) {
        ReferenceDatabase closing(std::move(*this));  // closed as the destructor closes
        path_ = std::move(other.path_);
        registration_ = std::move(other.registration_);
        hold_ = std::move(other.hold_);
        db_ = std::move(other.db_);
        vocabulary_ = std::move(other.vocabulary_);
    }
    return *this;
}
ReferenceDatabase::~ReferenceDatabase() {
    // A connection whose hold is broken must not checkpoint as it closes: its WAL may be
    // one another process deleted (its frames stale), and the database file may have
    // moved on without it. Its unsaved frames are lost either way; the file stays whole.
    if (db_ && hold_ && hold_->problem())
        sqlite3_db_config(db_.get(), SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
}

ReferenceDatabase ReferenceDatabase::create(const std::filesystem::path& file) {
    std::error_code ec;
    if (std::filesystem::exists(file, ec))
        throw Error(ErrorKind::Io, file.string() + ": already exists; refusing to overwrite it");
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(
        file.string().c_str(), &raw,
        SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr);
    ReferenceDatabase db(file, raw);
    try {
        if (rc != SQLITE_OK)
            fail(raw, file, "cannot create the database");
        configure(raw, file);
        exec(raw, file, ("PRAGMA application_id = " + std::to_string(kApplicationId)).c_str());
        migrate(raw, file, 0);
        db.takeHold();
    } catch (...) {
        // a half-made database is not left behind (a later create would say "already exists")
        db.db_.reset();
        for (const char* suffix : {"", "-wal", "-shm", "-journal"})
            std::filesystem::remove(file.string() + suffix, ec);
        throw;
    }
    return db;
}

ReferenceDatabase ReferenceDatabase::open(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw Error(ErrorKind::Io, file.string() + ": no such database");
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(file.string().c_str(), &raw,
                                   SQLITE_OPEN_READWRITE | SQLITE_OPEN_FULLMUTEX, nullptr);
    ReferenceDatabase db(file, raw);
    if (rc != SQLITE_OK)
        fail(raw, file, "cannot open the database");
    // Before the first read: a connection that meets another one closing (its WAL
    // checkpoint) or recovering the WAL index waits instead of failing "locked" at once.
    sqlite3_busy_timeout(raw, kBusyTimeoutMs);
    // Read-only checks first: nothing is written to a damaged or foreign file.
    int appId = 0;
    try {
        appId = pragmaInt(raw, file, "PRAGMA application_id");
    } catch (const Error&) {
        const int code = sqlite3_extended_errcode(raw) & 0xff;
        if (code == SQLITE_CANTOPEN || code == SQLITE_READONLY || code == SQLITE_PERM)
            throw Error(ErrorKind::Io,
                        file.string() + ": cannot be opened for writing (" + sqlite3_errmsg(raw) +
                            "): is the file or its folder read-only? srs needs to create its "
                            "-wal and -shm files beside it");
        if (isBusy(code))
            throw Error(ErrorKind::Io, lockedMessage(file));
        if (const std::string noRoom = noRoomMessage(raw, file); !noRoom.empty())
            throw Error(ErrorKind::Io, noRoom);
        if (code == SQLITE_IOERR)  // a read or a write of the -shm or -wal that failed
            throw Error(ErrorKind::Io, file.string() + ": cannot be read or written (" +
                                           sqlite3_errmsg(raw) + ", errno " +
                                           std::to_string(sqlite3_system_errno(raw)) +
                                           "); the file itself was not changed");
        throw Error(ErrorKind::Corrupt, file.string() + ": not an SQLite database, or damaged");
    }
    if (appId != kApplicationId)
        throw Error(ErrorKind::Corrupt, file.string() +
                                            ": not an srs reference database (application id " +
                                            std::to_string(appId) + ")");
    {
        Statement check(raw, file, "PRAGMA quick_check");
        std::string result;
        try {
            while (check.step())
                result += check.text(0) + " ";
        } catch (const Error&) {
            throw Error(ErrorKind::Corrupt,
                        file.string() + ": the database is damaged (quick_check failed)");
        }
        if (result != "ok ")
            throw Error(ErrorKind::Corrupt, file.string() + ": the database is damaged: " + result);
    }
    const int version = pragmaInt(raw, file, "PRAGMA user_version");
    if (version > kDatabaseSchemaVersion)
        throw Error(ErrorKind::Corrupt, file.string() + ": schema version " +
                                            std::to_string(version) + " is newer than this srs (" +
                                            std::to_string(kDatabaseSchemaVersion) + ")");
    if (version < 0)  // found by fuzz_database: it indexed the migrations with it
        throw Error(ErrorKind::Corrupt, file.string() + ": schema version " +
                                            std::to_string(version) +
                                            " is not one srs writes (the header is damaged)");
    configure(raw, file);
    migrate(raw, file, version);
    db.takeHold();
    return db;
}

int ReferenceDatabase::schemaVersion() const {
    return pragmaInt(db_.get(), path_, "PRAGMA user_version");
}

std::int64_t ReferenceDatabase::addScene(const NewScene& scene) {
    if (scene.name.empty())
        throw Error(ErrorKind::BadInput, path_.string() + ": a scene needs a name");
    if (findScene(scene.name))
        throw Error(ErrorKind::BadInput,
                    path_.string() + ": a scene named \"" + scene.name + "\" exists already");
    const std::string cell = serialiseSceneCell(scene.cell);
    nlohmann::json frames = scene.framePaths;
    Transaction t(db_.get(), path_, hold_.get());
    keepOneEncoding(db_.get(), path_, scene.cell.parametersHash, scene.parametersJson, scene.name);
    // an undone removal keeps its id (when still free) and creation time
    std::int64_t id = 0;
    if (scene.restoreId > 0) {
        Statement taken(db_.get(), path_, "SELECT 1 FROM scenes WHERE id = ?");
        taken.bind(1, scene.restoreId);
        if (!taken.step())
            id = scene.restoreId;
    }
    Statement s(db_.get(), path_,
                "INSERT INTO scenes(name, place, created, frames, thumbnail, notes, parameters, "
                "parameters_hash, keypoints, has_depth, cell, id) "
                "VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
    s.bind(1, scene.name)
        .bind(2, scene.place.empty() ? scene.name : scene.place)
        .bind(3, scene.restoreCreated.empty() ? nowIso8601() : scene.restoreCreated)
        .bind(4, frames.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))
        .bindBlob(5, scene.thumbnailPng.data(), scene.thumbnailPng.size())
        .bind(6, scene.notes)
        .bind(7, scene.parametersJson)
        .bind(8, hashHex(scene.cell.parametersHash))
        .bind(9, static_cast<std::int64_t>(scene.cell.keypointCount()))
        .bind(10, static_cast<std::int64_t>(scene.cell.hasDepth ? 1 : 0))
        .bindBlob(11, cell.data(), cell.size());
    if (id > 0)
        s.bind(12, id);
    else
        s.bindNull(12);  // a new rowid
    s.step();
    id = sqlite3_last_insert_rowid(db_.get());
    writeTags(db_.get(), path_, id, scene.tags);
    writeCellHash(db_.get(), path_, id, cell);
    updateShortlistVector(id, scene.cell);
    t.commit();
    return id;
}

std::vector<std::int64_t> ReferenceDatabase::addScenes(
    const std::vector<NewScene>& scenes,
    const std::function<void(std::size_t, std::size_t)>& progress) {
    std::vector<std::int64_t> ids;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        ids.push_back(addScene(scenes[i]));
        if (progress)
            progress(i + 1, scenes.size());
    }
    return ids;
}

void ReferenceDatabase::removeScene(std::int64_t id) {
    Transaction t(db_.get(), path_, hold_.get());
    Statement s(db_.get(), path_, "DELETE FROM scenes WHERE id = ?");
    s.bind(1, id);
    s.step();
    requireChanged(db_.get(), path_, id);
    t.commit();
}

void ReferenceDatabase::renameScene(std::int64_t id, const std::string& name) {
    if (name.empty())
        throw Error(ErrorKind::BadInput, path_.string() + ": a scene needs a name");
    if (const auto other = findScene(name); other && *other != id)
        throw Error(ErrorKind::BadInput,
                    path_.string() + ": a scene named \"" + name + "\" exists already");
    updateText(id, "UPDATE scenes SET name = ? WHERE id = ?", name);
}

void ReferenceDatabase::setTags(std::int64_t id, const std::vector<std::string>& tags) {
    Transaction t(db_.get(), path_, hold_.get());
    {
        Statement s(db_.get(), path_, "SELECT 1 FROM scenes WHERE id = ?");
        s.bind(1, id);
        if (!s.step())
            throw Error(ErrorKind::BadInput,
                        path_.string() + ": no scene with id " + std::to_string(id));
    }
    writeTags(db_.get(), path_, id, tags);
    t.commit();
}

void ReferenceDatabase::setNotes(std::int64_t id, const std::string& notes) {
    updateText(id, "UPDATE scenes SET notes = ? WHERE id = ?", notes);
}

void ReferenceDatabase::setPlace(std::int64_t id, const std::string& place) {
    updateText(id, "UPDATE scenes SET place = ? WHERE id = ?", place);
}

void ReferenceDatabase::updateText(std::int64_t id, const char* sql, const std::string& value) {
    Transaction t(db_.get(), path_, hold_.get());
    Statement s(db_.get(), path_, sql);
    s.bind(1, value).bind(2, id);
    s.step();
    requireChanged(db_.get(), path_, id);
    t.commit();
}

namespace {

/// Inside a write transaction: one scene's new encoding.
void writeEncoding(sqlite3* db, const std::filesystem::path& file, std::int64_t id,
                   const std::string& bytes, const SceneCell& cell,
                   const std::string& parametersJson) {
    Statement s(db, file,
                "UPDATE scenes SET cell = ?, parameters = ?, parameters_hash = ?, keypoints = ?, "
                "has_depth = ? "
                "WHERE id = ?");
    s.bindBlob(1, bytes.data(), bytes.size())
        .bind(2, parametersJson)
        .bind(3, hashHex(cell.parametersHash))
        .bind(4, static_cast<std::int64_t>(cell.keypointCount()))
        .bind(5, static_cast<std::int64_t>(cell.hasDepth ? 1 : 0))
        .bind(6, id);
    s.step();
    requireChanged(db, file, id);
    writeCellHash(db, file, id, bytes);
}

/// Inside a write transaction: the database's parameters, refused while a scene is
/// encoded otherwise.
void writeStoredParameters(sqlite3* db, const std::filesystem::path& file,
                           const StoredParameters& p) {
    Statement other(db, file,
                    "SELECT name, parameters FROM scenes WHERE parameters_hash <> ? ORDER BY id");
    other.bind(1, hashHex(p.encodingHash));
    if (other.step()) {
        std::size_t n = 1;
        const std::string name = other.text(0), json = other.text(1);
        while (other.step())
            ++n;
        throw Error(ErrorKind::BadInput,
                    file.string() + ": " + std::to_string(n) + " scene" +
                        (n == 1 ? " is" : "s are") + " encoded otherwise than the parameters " +
                        p.profile + " (scene \"" + name +
                        "\": " + encodingDifferencesInWords(json, p.json) +
                        "); a database's parameters change only with the encoding of every "
                        "scene (re-encode them)");
    }
    Statement s(db, file,
                "INSERT OR REPLACE INTO database_parameters(id, json, encoding_hash, profile, "
                "made) VALUES (1,?,?,?,?)");
    s.bind(1, p.json)
        .bind(2, hashHex(p.encodingHash))
        .bind(3, p.profile)
        .bind(4, p.made.empty() ? nowIso8601() : p.made);
    s.step();
}

}  // namespace

void ReferenceDatabase::updateEncoding(std::int64_t id, const SceneCell& cell,
                                       const std::string& parametersJson) {
    updateEncodings({{id, &cell, &parametersJson}});
}

void ReferenceDatabase::updateEncodings(const std::vector<EncodingUpdate>& updates,
                                        const std::optional<StoredParameters>& parameters) {
    Transaction t(db_.get(), path_, hold_.get());
    for (const auto& u : updates) {
        writeEncoding(db_.get(), path_, u.id, serialiseSceneCell(*u.cell), *u.cell,
                      *u.parametersJson);
        updateShortlistVector(u.id, *u.cell);
    }
    if (parameters)
        writeStoredParameters(db_.get(), path_, *parameters);
    t.commit();
}

std::optional<StoredParameters> ReferenceDatabase::storedParameters() const {
    return readStoredParameters(db_.get(), path_);
}

void ReferenceDatabase::setStoredParameters(const StoredParameters& parameters) {
    Transaction t(db_.get(), path_, hold_.get());
    writeStoredParameters(db_.get(), path_, parameters);
    t.commit();
}

std::vector<SceneSummary> ReferenceDatabase::listScenes() const {
    Statement s(db_.get(), path_, (std::string(kSummaryColumns) + " ORDER BY id").c_str());
    std::vector<SceneSummary> out;
    while (s.step())
        out.push_back(summaryFrom(db_.get(), path_, s));
    return out;
}

std::optional<SceneSummary> ReferenceDatabase::sceneSummary(std::int64_t id) const {
    Statement s(db_.get(), path_, (std::string(kSummaryColumns) + " WHERE id = ?").c_str());
    s.bind(1, id);
    if (!s.step())
        return std::nullopt;
    return summaryFrom(db_.get(), path_, s);
}

std::optional<std::int64_t> ReferenceDatabase::findScene(const std::string& name) const {
    Statement s(db_.get(), path_, "SELECT id FROM scenes WHERE name = ?");
    s.bind(1, name);
    if (s.step())
        return s.integer(0);
    return std::nullopt;
}

SceneRecord ReferenceDatabase::scene(std::int64_t id) const {
    Statement s(db_.get(), path_, (std::string(kSummaryColumns) + " WHERE id = ?").c_str());
    s.bind(1, id);
    if (!s.step())
        throw Error(ErrorKind::BadInput,
                    path_.string() + ": no scene with id " + std::to_string(id));
    SceneRecord r;
    r.summary = summaryFrom(db_.get(), path_, s);
    Statement b(db_.get(), path_, "SELECT thumbnail, parameters, cell FROM scenes WHERE id = ?");
    b.bind(1, id);
    b.step();
    const std::string thumb = b.blob(0);
    r.thumbnailPng.assign(thumb.begin(), thumb.end());
    r.parametersJson = b.text(1);
    r.cell = deserialiseSceneCell(b.blob(2), path_.string() + " scene " + std::to_string(id));
    return r;
}

std::vector<unsigned char> ReferenceDatabase::thumbnail(std::int64_t id) const {
    Statement s(db_.get(), path_, "SELECT thumbnail FROM scenes WHERE id = ?");
    s.bind(1, id);
    if (!s.step())
        throw Error(ErrorKind::BadInput,
                    path_.string() + ": no scene with id " + std::to_string(id));
    const std::string png = s.blob(0);
    return {png.begin(), png.end()};
}

std::string ReferenceDatabase::parametersJsonOf(std::int64_t id) const {
    Statement s(db_.get(), path_, "SELECT parameters FROM scenes WHERE id = ?");
    s.bind(1, id);
    if (!s.step())
        throw Error(ErrorKind::BadInput,
                    path_.string() + ": no scene with id " + std::to_string(id));
    return s.text(0);
}

std::optional<std::string> ReferenceDatabase::calibration(std::uint64_t parametersHash) const {
    Statement s(db_.get(), path_, "SELECT json FROM calibrations WHERE parameters_hash = ?");
    s.bind(1, hashHex(parametersHash));
    if (!s.step())
        return std::nullopt;
    return s.text(0);
}

void ReferenceDatabase::storeCalibration(std::uint64_t parametersHash, const std::string& json) {
    Transaction t(db_.get(), path_, hold_.get());
    Statement s(db_.get(), path_,
                "INSERT OR REPLACE INTO calibrations(parameters_hash, made, json) VALUES (?,?,?)");
    s.bind(1, hashHex(parametersHash)).bind(2, nowIso8601()).bind(3, json);
    s.step();
    t.commit();
}

std::size_t ReferenceDatabase::sceneCount() const {
    return static_cast<std::size_t>(pragmaInt(db_.get(), path_, "SELECT COUNT(*) FROM scenes"));
}

}  // namespace srs

namespace srs {

const VladVocabulary* ReferenceDatabase::currentVocabulary() const {
    const std::string hash = storedVocabularyHash(db_.get(), path_);
    if (hash.empty()) {
        vocabulary_.reset();
        return nullptr;
    }
    if (!vocabulary_ || hashHex(vocabulary_->hash()) != hash) {
        Statement s(db_.get(), path_, "SELECT vocabulary FROM shortlist_vocabulary WHERE id = 1");
        s.step();
        auto v = VladVocabulary::deserialise(s.blob(0), path_.string());
        if (hashHex(v.hash()) != hash)
            throw Error(ErrorKind::Corrupt, path_.string() +
                                                ": the shortlist vocabulary does not match its "
                                                "hash (srs db index --rebuild makes a new one)");
        vocabulary_ = std::make_shared<const VladVocabulary>(std::move(v));
    }
    return vocabulary_.get();
}

void ReferenceDatabase::updateShortlistVector(std::int64_t id, const SceneCell& cell) {
    const VladVocabulary* vocabulary = nullptr;
    try {
        vocabulary = currentVocabulary();
    } catch (const Error& e) {
        if (e.kind() != ErrorKind::Corrupt)
            throw;
        return;  // a damaged index never blocks a scene; the query rebuilds or refuses it
    }
    if (vocabulary)
        (void)writeShortlistVector(db_.get(), path_, id, hashHex(vocabulary->hash()),
                                   vocabulary->describe(cell));
}

std::optional<VladVocabulary> ReferenceDatabase::shortlistVocabulary() const {
    const auto* v = currentVocabulary();
    if (!v)
        return std::nullopt;
    return *v;
}

std::optional<std::string> ReferenceDatabase::shortlistVocabularyMade() const {
    Statement s(db_.get(), path_,
                "SELECT made || ', trained on ' || trained_on || ' scenes' FROM "
                "shortlist_vocabulary WHERE id = 1");
    if (!s.step())
        return std::nullopt;
    return s.text(0);
}

void ReferenceDatabase::storeShortlistIndex(const VladVocabulary& vocabulary, std::size_t trainedOn,
                                            const std::vector<ShortlistVector>& vectors) {
    const std::string blob = vocabulary.serialise();
    const std::string hash = hashHex(vocabulary.hash());
    Transaction t(db_.get(), path_, hold_.get());
    exec(db_.get(), path_, "DELETE FROM shortlist_vectors");
    Statement s(db_.get(), path_,
                "INSERT OR REPLACE INTO shortlist_vocabulary(id, hash, made, trained_on, "
                "vocabulary) VALUES (1,?,?,?,?)");
    s.bind(1, hash)
        .bind(2, nowIso8601())
        .bind(3, static_cast<std::int64_t>(trainedOn))
        .bindBlob(4, blob.data(), blob.size());
    s.step();
    writeVectorsOfExistingScenes(db_.get(), path_, hash, vectors);
    t.commit();
    vocabulary_.reset();
}

void ReferenceDatabase::storeShortlistVectors(std::uint64_t vocabularyHash,
                                              const std::vector<ShortlistVector>& vectors) {
    Transaction t(db_.get(), path_, hold_.get());
    const std::string hash = hashHex(vocabularyHash);
    if (storedVocabularyHash(db_.get(), path_) != hash)
        throw Error(ErrorKind::BadInput, path_.string() +
                                             ": the shortlist vocabulary changed meanwhile; "
                                             "its vectors were not stored");
    writeVectorsOfExistingScenes(db_.get(), path_, hash, vectors);
    t.commit();
}

void ReferenceDatabase::dropShortlistIndex() {
    Transaction t(db_.get(), path_, hold_.get());
    exec(db_.get(), path_, "DELETE FROM shortlist_vectors");
    exec(db_.get(), path_, "DELETE FROM shortlist_vocabulary");
    t.commit();
    vocabulary_.reset();
}

StoredShortlistVectors ReferenceDatabase::shortlistVectors(const VladVocabulary& vocabulary) const {
    StoredShortlistVectors out;
    const std::string hash = hashHex(vocabulary.hash());
    const std::size_t bytes = vocabulary.dimension() * sizeof(float);
    const std::size_t scenes = sceneCount();
    out.ids.reserve(scenes);
    out.data.reserve(scenes * vocabulary.dimension());  // one allocation, no regrowth
    Statement s(db_.get(), path_,
                "SELECT scenes.id, v.vocabulary_hash, v.vector, v.scene_key, scenes.created, "
                "scenes.parameters_hash, scenes.keypoints, scenes.has_depth, c.hash FROM scenes "
                "LEFT JOIN shortlist_vectors AS v ON v.scene_id = scenes.id LEFT JOIN "
                "cell_hashes AS c ON c.scene_id = scenes.id ORDER BY scenes.id");
    while (s.step()) {
        const std::int64_t id = s.integer(0);
        const auto* p = static_cast<const char*>(sqlite3_column_blob(s.raw(), 2));
        const auto n = static_cast<std::size_t>(sqlite3_column_bytes(s.raw(), 2));
        if (s.text(1) != hash || !p || n != bytes ||
            s.text(3) !=
                sceneKeyOf(id, s.text(4), s.text(5), s.integer(6), s.integer(7) != 0, s.text(8))) {
            // missing, of another vocabulary, damaged, or made for another scene row
            // (copied in from another database, or from before schema 6)
            out.stale.push_back(id);
            continue;
        }
        const std::size_t at = out.data.size();
        out.data.resize(at + vocabulary.dimension());
        std::memcpy(out.data.data() + at, p, bytes);
        const bool finite = std::all_of(out.data.begin() + static_cast<std::ptrdiff_t>(at),
                                        out.data.end(), [](float v) { return std::isfinite(v); });
        if (!finite) {
            out.data.resize(at);
            out.stale.push_back(id);
            continue;
        }
        out.ids.push_back(id);
    }
    return out;
}

}  // namespace srs
