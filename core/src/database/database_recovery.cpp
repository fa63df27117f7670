#include "srs/database/database_recovery.hpp"

#include <sqlite3.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "database_format.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/error.hpp"
#include "srs/scene/scene_cell_file.hpp"

namespace srs {

namespace {

struct Closer {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
using Connection = std::unique_ptr<sqlite3, Closer>;

struct Finaliser {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Query = std::unique_ptr<sqlite3_stmt, Finaliser>;

/// `file` read-only: nothing, not even a checkpoint as it closes, is written to it.
Connection openReadOnly(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw Error(ErrorKind::Io, file.string() + ": no such database");
    if (!std::filesystem::is_regular_file(file, ec))  // a FIFO would block the open forever
        throw Error(ErrorKind::Io, file.string() +
                                       ": not a regular file (a folder, a FIFO, a "
                                       "device or a socket), not a database");
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
    Connection db(raw);
    if (rc != SQLITE_OK)
        throw Error(ErrorKind::Io, file.string() + ": cannot be opened (" +
                                       (raw ? sqlite3_errmsg(raw) : "out of memory") + ")");
    sqlite3_db_config(raw, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    sqlite3_busy_timeout(raw, 5000);
    return db;
}

Query prepare(sqlite3* db, const char* sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK)
        return Query(nullptr);
    return Query(s);
}

std::string text(sqlite3_stmt* s, int c) {
    const auto* p = sqlite3_column_text(s, c);
    return p ? std::string(reinterpret_cast<const char*>(p),
                           static_cast<std::size_t>(sqlite3_column_bytes(s, c)))
             : std::string();
}

std::string blob(sqlite3_stmt* s, int c) {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(s, c));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(s, c))) : std::string();
}

/// Why `db` is no srs database SQLite can read at all; empty when it is one.
std::string whyUnreadable(sqlite3* db) {
    const Query id = prepare(db, "PRAGMA application_id");
    if (!id || sqlite3_step(id.get()) != SQLITE_ROW)
        return std::string("not an SQLite database, or damaged beyond reading (") +
               sqlite3_errmsg(db) + ")";
    if (const int found = sqlite3_column_int(id.get(), 0); found != detail::kApplicationId)
        return "not an srs reference database (application id " + std::to_string(found) + ")";
    return {};
}

/// The scene ids a scan of the table finds; `stopped` says where a damaged table ended it.
std::vector<std::int64_t> sceneIds(sqlite3* db, std::string& stopped) {
    std::vector<std::int64_t> ids;
    const Query q = prepare(db, "SELECT id FROM scenes ORDER BY id");
    if (!q) {
        stopped = std::string("the scenes table cannot be read (") + sqlite3_errmsg(db) + ")";
        return ids;
    }
    int rc = 0;
    while ((rc = sqlite3_step(q.get())) == SQLITE_ROW)
        ids.push_back(sqlite3_column_int64(q.get(), 0));
    if (rc != SQLITE_DONE)
        stopped = "the scan of the scenes table stopped after " + std::to_string(ids.size()) +
                  " rows (" + sqlite3_errmsg(db) + ")";
    return ids;
}

/// Scene `id` read whole, or why it cannot be.
struct ReadScene {
    std::optional<NewScene> scene;
    UnreadableScene problem;
};

ReadScene readScene(sqlite3* db, const std::filesystem::path& file, std::int64_t id) {
    ReadScene out;
    out.problem.id = id;
    const auto fail = [&](const std::string& why) {
        out.problem.why = why;
        return out;
    };
    const Query q = prepare(db,
                            "SELECT name, place, created, frames, notes, parameters, thumbnail, "
                            "cell FROM scenes WHERE id = ?");
    if (!q)
        return fail(std::string("cannot be read (") + sqlite3_errmsg(db) + ")");
    sqlite3_bind_int64(q.get(), 1, id);
    if (sqlite3_step(q.get()) != SQLITE_ROW)
        return fail(std::string("its row cannot be read (") + sqlite3_errmsg(db) + ")");
    NewScene s;
    s.name = out.problem.name = text(q.get(), 0);
    s.place = text(q.get(), 1);
    s.restoreCreated = text(q.get(), 2);
    s.restoreId = id;
    s.notes = text(q.get(), 4);
    s.parametersJson = text(q.get(), 5);
    const std::string thumbnail = blob(q.get(), 6);
    s.thumbnailPng.assign(thumbnail.begin(), thumbnail.end());
    const std::string cell = blob(q.get(), 7);
    if (s.name.empty())
        return fail("it has no name");
    try {
        for (const auto& f : nlohmann::json::parse(text(q.get(), 3)))
            s.framePaths.push_back(f.get<std::string>());
    } catch (const nlohmann::json::exception&) {
        return fail("its frame paths are damaged");
    }
    // the hash written with the cell (schema 6 on): a blob damaged in place still parses
    if (const Query h = prepare(db, "SELECT hash FROM cell_hashes WHERE scene_id = ?")) {
        sqlite3_bind_int64(h.get(), 1, id);
        if (sqlite3_step(h.get()) == SQLITE_ROW) {
            if (text(h.get(), 0) != detail::cellHashOf(cell))
                return fail("its Scene cell's bytes differ from the hash stored with them");
        }
    }
    try {
        s.cell = deserialiseSceneCell(cell, file.string() + " scene " + std::to_string(id));
    } catch (const Error& e) {
        return fail(std::string("its Scene cell is damaged (") + e.what() + ")");
    }
    if (const Query t = prepare(db, "SELECT tag FROM tags WHERE scene_id = ? ORDER BY tag")) {
        sqlite3_bind_int64(t.get(), 1, id);
        int rc = 0;
        while ((rc = sqlite3_step(t.get())) == SQLITE_ROW)
            s.tags.push_back(text(t.get(), 0));
        if (rc != SQLITE_DONE)
            return fail(std::string("its tags cannot be read (") + sqlite3_errmsg(db) + ")");
    }
    out.scene = std::move(s);
    return out;
}

/// The damaged file's own parameters (schema 7), when they can still be read.
std::optional<StoredParameters> storedParametersOf(sqlite3* db) {
    const Query q = prepare(
        db, "SELECT json, encoding_hash, profile, made FROM database_parameters WHERE id = 1");
    if (!q || sqlite3_step(q.get()) != SQLITE_ROW)
        return std::nullopt;
    const auto hash = detail::hashFromHex(text(q.get(), 1));
    if (!hash)
        return std::nullopt;
    return StoredParameters{text(q.get(), 0), *hash, text(q.get(), 2), text(q.get(), 3)};
}

}  // namespace

DatabaseCheck checkDatabase(const std::filesystem::path& file) {
    DatabaseCheck c;
    c.file = file;
    const Connection db = openReadOnly(file);
    c.unreadable = whyUnreadable(db.get());
    if (!c.unreadable.empty())
        return c;
    if (const Query q = prepare(db.get(), "PRAGMA integrity_check(100)")) {
        int rc = 0;
        while ((rc = sqlite3_step(q.get())) == SQLITE_ROW)
            if (const std::string row = text(q.get(), 0); row != "ok")
                c.integrity.push_back(row);
        if (rc != SQLITE_DONE)
            c.integrity.push_back(std::string("integrity_check stopped: ") +
                                  sqlite3_errmsg(db.get()));
    } else {
        c.integrity.push_back(std::string("integrity_check cannot run: ") +
                              sqlite3_errmsg(db.get()));
    }
    std::string stopped;
    const auto ids = sceneIds(db.get(), stopped);
    if (!stopped.empty())
        c.integrity.push_back(stopped);
    c.scenes = ids.size();
    for (const auto sceneId : ids)
        if (auto r = readScene(db.get(), file, sceneId); !r.scene)
            c.damagedScenes.push_back(std::move(r.problem));
    c.whole = c.integrity.empty() && c.damagedScenes.empty();
    return c;
}

DatabaseRecovery recoverDatabase(const std::filesystem::path& from, const std::filesystem::path& to,
                                 const std::function<bool(std::size_t, std::size_t)>& progress) {
    DatabaseRecovery r;
    r.from = from;
    r.to = to;
    const Connection db = openReadOnly(from);
    if (const std::string why = whyUnreadable(db.get()); !why.empty())
        throw Error(ErrorKind::Corrupt,
                    from.string() + ": " + why + "; no scene can be recovered from it");
    std::string stopped;
    const auto ids = sceneIds(db.get(), stopped);
    {
        auto out = ReferenceDatabase::create(to);  // refuses an existing file
        if (const auto parameters = storedParametersOf(db.get()))
            out.setStoredParameters(*parameters);
        for (std::size_t i = 0; i < ids.size() && !r.cancelled; ++i) {
            auto read = readScene(db.get(), from, ids[i]);
            if (read.scene) {
                try {  // the copy never mixes encodings: a scene encoded otherwise is lost
                    out.addScene(*read.scene);
                    r.recovered.push_back(read.scene->name);
                } catch (const Error& e) {
                    if (e.kind() != ErrorKind::BadInput)
                        throw;
                    r.lost.push_back({ids[i], read.scene->name, e.what()});
                }
            } else {
                r.lost.push_back(std::move(read.problem));
            }
            r.cancelled = progress && !progress(i + 1, ids.size());
        }
    }
    if (r.cancelled) {  // no half-made copy is left behind
        std::error_code ec;
        for (const char* suffix : {"", "-wal", "-shm"})
            std::filesystem::remove(to.string() + suffix, ec);
        r.recovered.clear();
        r.lost.clear();
    }
    return r;
}

}  // namespace srs
