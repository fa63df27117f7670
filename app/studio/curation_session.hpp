#pragma once
// Hand curation of a reference database: the writable connection, the
// QUndoStack, and stable handles to scenes. Every edit is one database
// transaction (one per scene for bulk edits) made by a QUndoCommand
// (curation_commands.hpp), so a crash or kill loses nothing committed.
//
// Scene ids are SQLite rowids and can be reused once a scene is removed, so
// commands never hold an id: they hold a Handle (a shared id) that the session
// re-points when an undo adds the scene back under a new id.
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "srs/database/reference_database.hpp"

namespace srs::studio {

enum class SceneField { Name, Place, Tags, Notes };

class CurationSession : public QObject {
    Q_OBJECT
  public:
    using Handle = std::shared_ptr<std::int64_t>;

    /// Opens `path` for writing; throws srs::Error naming it (missing, damaged, foreign).
    explicit CurationSession(const QString& path, QObject* parent = nullptr);
    /// Creates a new, empty database; throws srs::Error(Io) when the file exists.
    [[nodiscard]] static std::unique_ptr<CurationSession> create(const QString& path);

    [[nodiscard]] QString path() const { return path_; }
    [[nodiscard]] ReferenceDatabase& database() { return database_; }
    [[nodiscard]] QUndoStack* undoStack() { return &undo_; }
    /// The handle of a scene now in the database (the same one for the same scene).
    [[nodiscard]] Handle handle(std::int64_t id);

    // The edits the commands make. Each is a transaction; throw srs::Error.
    void setField(const Handle& scene, SceneField field, const std::string& value);
    [[nodiscard]] std::string field(const Handle& scene, SceneField field) const;
    /// Removes the scenes and returns them whole (to add them back).
    std::vector<NewScene> remove(const std::vector<Handle>& scenes);
    /// Adds the scenes (again); each handle then points at its scene's new id.
    void add(const std::vector<Handle>& handles, const std::vector<NewScene>& scenes);
    /// Several scenes' encodings and then, when given, the database's parameters, in one
    /// transaction (ReferenceDatabase::updateEncodings).
    void updateEncodings(const std::vector<EncodingUpdate>& updates,
                         const std::optional<StoredParameters>& parameters);

    /// Runs `edit`; on srs::Error emits failed() with the message and returns false.
    template <typename Edit>
    bool attempt(Edit&& edit) {
        try {
            edit();
            emit changed();
            return true;
        } catch (const std::exception& e) {
            lastError_ = QString::fromStdString(e.what());
            emit failed(lastError_);
            emit changed();
            return false;
        }
    }
    [[nodiscard]] QString lastError() const { return lastError_; }
    /// The ids of the scenes edited, removed or added since the last call (a removed
    /// scene's old id, an added one's new id), in id order; the studio reads only
    /// these rows again (StudioDatabase's incremental update).
    [[nodiscard]] std::vector<std::int64_t> takeTouched();

  signals:
    /// The database changed (after every edit, undo and redo).
    void changed();
    void failed(const QString& message);

  private:
    CurationSession(const QString& path, ReferenceDatabase database, QObject* parent);

    QString path_;
    ReferenceDatabase database_;
    QUndoStack undo_;
    std::map<std::int64_t, Handle> handles_;  ///< scenes now in the database
    std::set<std::int64_t> touched_;          ///< since the last takeTouched()
    QString lastError_;
};

/// "a, b, c" → {"a", "b", "c"} (trimmed, empty ones dropped, duplicates once).
[[nodiscard]] std::vector<std::string> splitTags(const QString& text);
[[nodiscard]] QString joinTags(const std::vector<std::string>& tags);

}  // namespace srs::studio
