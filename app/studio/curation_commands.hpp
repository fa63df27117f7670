#pragma once
// The undoable edits of a reference database (QUndoCommand): one field of a
// scene, adding or removing a set of scenes, replacing encodings. Each
// redo/undo is a database transaction per scene; a failed one reports
// through CurationSession::failed and leaves the database as it was.
#include <QUndoCommand>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "curation_session.hpp"

namespace srs::studio {

/// Rename, re-place, re-tag (tags joined by ", ") or annotate one scene.
class EditSceneCommand : public QUndoCommand {
  public:
    EditSceneCommand(CurationSession& session, CurationSession::Handle scene, SceneField field,
                     std::string before, std::string after);
    void undo() override;
    void redo() override;

  private:
    CurationSession& session_;
    CurationSession::Handle scene_;
    SceneField field_;
    std::string before_, after_;
};

/// Adds (import) or removes (delete) a set of scenes; the inverse keeps the
/// scenes whole in memory. `alreadyDone`: the first redo finds the change
/// made (an import committed by its background job) and does nothing.
class SceneSetCommand : public QUndoCommand {
  public:
    enum class Kind { Add, Remove };
    SceneSetCommand(CurationSession& session, Kind kind,
                    std::vector<CurationSession::Handle> scenes, bool alreadyDone,
                    const QString& text);
    void undo() override;
    void redo() override;

  private:
    void addBack();
    void takeAway();
    CurationSession& session_;
    Kind kind_;
    std::vector<CurationSession::Handle> handles_;
    std::vector<NewScene> scenes_;  ///< while removed
    bool skipRedo_;
};

/// Replaces the encodings of scenes (re-encoding with other parameters).
struct EncodingChange {
    CurationSession::Handle scene;
    SceneCell before, after;
    std::string beforeJson, afterJson;
};

class ReencodeCommand : public QUndoCommand {
  public:
    /// `parameters` (before, after): the database's own, when the re-encoding changes them
    /// (every scene, with another encoding); written in the same transaction as the cells.
    ReencodeCommand(CurationSession& session, std::vector<EncodingChange> changes,
                    std::optional<std::pair<StoredParameters, StoredParameters>> parameters);
    void undo() override;
    void redo() override;

  private:
    void write(bool after);
    CurationSession& session_;
    std::vector<EncodingChange> changes_;
    std::optional<std::pair<StoredParameters, StoredParameters>> parameters_;
};

}  // namespace srs::studio
