#pragma once
// The "is this a new place?" review of an import (thesis sec 1.3, 8.3), as Qt-free
// controllers shared by `srs db add --review` and the studio's import:
//  1. ImportExaminer (a worker): encodes every item with the database's parameters and
//     queries it against the database's references and the items of the same import
//     examined before it. An ACCEPT means the scene matches a place already there.
//  2. review (the caller): the CLI prints each verdict, the studio shows it with the
//     match, and the user (or --skip-matching) chooses what to add.
//  3. ImportCommitter (a worker): adds the chosen scenes, one transaction each, so a kill
//     keeps every scene committed before it and nothing half written.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "srs/database/reference_database.hpp"
#include "srs/database/shortlist.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/session/job_progress.hpp"

namespace srs {

struct ImportItem {
    std::string name;
    std::string place;                          ///< empty: the name
    std::vector<std::filesystem::path> frames;  ///< f1[, f2]
    std::vector<std::string> tags;
};

/// A database reference as the examination compares with it.
struct IndexedReference {
    int index = -1;  ///< in the caller's list of the database's scenes (sceneNames())
    ReferenceScene scene;
};

/// Where an examination finds the database's references for a new scene.
class ImportReferences {
  public:
    virtual ~ImportReferences() = default;
    /// Every scene name of the database, in its scene order (the indices above).
    [[nodiscard]] virtual std::vector<std::string> sceneNames() const = 0;
    /// The references to compare `test` with: every scene, or the shortlist of a
    /// large database (shortlist.exhaustive_below, shortlist.k; docs/scale.md).
    [[nodiscard]] virtual std::vector<IndexedReference> referencesFor(
        const SceneCell& test, const Parameters& parameters) const = 0;
};

/// ImportReferences over an open ReferenceDatabase (the CLI). The database must outlive it.
class DatabaseImportReferences final : public ImportReferences {
  public:
    explicit DatabaseImportReferences(ReferenceDatabase& db);
    [[nodiscard]] std::vector<std::string> sceneNames() const override;
    [[nodiscard]] std::vector<IndexedReference> referencesFor(
        const SceneCell& test, const Parameters& parameters) const override;

  private:
    ReferenceDatabase& db_;
    std::vector<SceneSummary> scenes_;
    mutable std::optional<std::vector<ReferenceScene>> all_;  ///< read on first use
    mutable std::optional<ShortlistSearcher> searcher_;
    mutable bool noIndex_ = false;  ///< the index could not be opened: compare with all
};

struct ImportCandidate {
    ImportItem item;
    std::string name;     ///< unique in the database (item.name, or name-2, ...)
    NewScene scene;       ///< encoded, with its thumbnail
    std::string error;    ///< could not be encoded (then never added)
    DecisionTrace trace;  ///< the query against the database and the import so far
    /// The SRS accepted a reference: one of the database's (matchedIndex), or a scene
    /// of this import examined before it and to be added (matchedCandidate).
    bool matchesExisting = false;
    std::string matchedReference;  ///< its name
    int matchedIndex = -1;         ///< its index in sceneNames() (-1: an import)
    int matchedCandidate = -1;     ///< or the index of the earlier candidate it matches
    std::optional<SceneComparison> comparison;  ///< with the matched reference (for drawing)
    bool add = true;                            ///< to be added (default: encoded and a new place)

    /// One line for a report: "new place", "matches graf1 (in the database), G_cand =
    /// 0.066 >= D*_min = 0.050", "matches graf1 (earlier in this import) ..." or the error.
    [[nodiscard]] std::string verdict() const;
};

/// Step 1. Each item is queried against `references` (none: an empty database) and the
/// items before it that are to be added, so two photos of one new place in one import
/// are caught too. `step(done, total, item)` before each item and (total, total) at the
/// end; false cancels and returns what was examined so far. `each` sees every candidate
/// as soon as it is examined, and may clear its `add` (an import without review commits
/// it there: steps 1-3 streamed).
class ImportExaminer {
  public:
    ImportExaminer(const ImportReferences* references, const Parameters& parameters);
    [[nodiscard]] std::vector<ImportCandidate> run(
        const std::vector<ImportItem>& items, const JobStep& step = {},
        const std::function<void(ImportCandidate&)>& each = {}) const;

  private:
    const ImportReferences* references_;
    Parameters parameters_;
};

/// Step 3: adds the candidates marked `add` (and encoded) to the database at `path`, on a
/// connection of its own, one transaction each, in order. `step(done, total, name)`
/// before each (no call at the end), false cancels; `committed(name, id)` after each commit.
/// Returns the ids added. Throws srs::Error naming the database or the scene.
class ImportCommitter {
  public:
    explicit ImportCommitter(std::filesystem::path database);
    std::vector<std::int64_t> run(
        const std::vector<ImportCandidate>& candidates, const JobStep& step = {},
        const std::function<void(const std::string&, std::int64_t)>& committed = {}) const;
    /// Adds one candidate now, in its own transaction, on a connection kept for the next
    /// (an import without review commits each scene as soon as it is examined).
    std::int64_t add(const ImportCandidate& candidate);

  private:
    std::filesystem::path database_;
    std::optional<ReferenceDatabase> open_;  ///< add()'s connection
};

}  // namespace srs
