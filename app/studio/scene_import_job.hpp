#pragma once
// Importing reference scenes into a database, in three steps:
//  1. examine (background): encode every item with the database's parameters
//     and query it against the database's references — the thesis's "is this
//     a new place?" (sec 1.3, 8.3): an ACCEPT means the scene matches a
//     reference already there;
//  2. review (GUI): the user sees each verdict and the match, and chooses
//     what to add (by default the new places);
//  3. commit (background): adds the chosen scenes, one transaction each, so a
//     kill keeps every scene committed before it and nothing half written.
#include <QString>
#include <QStringList>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "srs/database/frame_pattern.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"
#include "studio_database.hpp"

namespace srs::studio {

struct ImportItem {
    std::string name;
    std::string place;                          ///< empty: the name
    std::vector<std::filesystem::path> frames;  ///< f1[, f2]
    std::vector<std::string> tags;
};

struct ImportItems {
    std::vector<ImportItem> items;
    QStringList skipped;  ///< files that made no scene, with why
};

/// One image: a single-frame scene; two: a sideways pair (the first is f1).
/// The name is f1's base name. Throws srs::Error(BadInput) for 0 or > 2 files.
[[nodiscard]] ImportItems importItemsFromFiles(const QStringList& files);
/// The folder import's naming patterns to offer, in order: f1 / f2 side by
/// side, one folder per scene (Middlebury), L / R suffixes, single frames.
[[nodiscard]] const std::vector<FramePattern>& folderPatternPresets();
/// A folder of scenes by a pattern (srs::findPatternScenes).
[[nodiscard]] ImportItems importItemsFromFolder(const QString& folder, const FramePattern& pattern);
/// The references of a recognition manifest (id, place, frames).
[[nodiscard]] ImportItems importItemsFromManifest(const QString& manifest);

/// What was dropped onto the library (local paths), as the import it asks for:
/// - one folder: its scenes by the first of folderPatternPresets() that finds
///   a scene (the pair patterns first, so single frames only when no pair);
/// - one .json file: a manifest's references;
/// - one or two images: as importItemsFromFiles, the two in name order (f1
///   first: aloeL before aloeR, view1 before view5);
/// - three or more images: one single-frame scene each.
/// Throws srs::Error(BadInput) naming the path for anything else (a mix of
/// folders and files, a file that is not an image, a path that does not exist).
[[nodiscard]] ImportItems importItemsFromDrop(const QStringList& paths);

struct ImportCandidate {
    ImportItem item;
    std::string name;     ///< unique in the database (item.name, or name-2, ...)
    NewScene scene;       ///< encoded, with its thumbnail
    QString error;        ///< could not be encoded (then never added)
    DecisionTrace trace;  ///< the query against the database
    /// The SRS accepted a reference: one of the database's, or a scene of
    /// this import examined before it and to be added (matchedCandidate).
    bool matchesExisting = false;
    std::string matchedReference;  ///< its name
    int matchedIndex = -1;         ///< its index in the database's scenes (-1: an import)
    int matchedCandidate = -1;     ///< or the index of the earlier candidate it matches
    std::optional<SceneComparison> comparison;  ///< with the matched reference (for drawing)
    bool add = true;                            ///< to be added (default: encoded and a new place)
};

/// Step 1. Each item is queried against the database's references and the
/// items before it that are to be added (after `each`), so two photos of one
/// new place in one import are caught too. `step(done, total, name)` before
/// each item; false stops (returns what was examined so far). `each` sees
/// every candidate as soon as it is examined (an import without review
/// commits it there: steps 1-3 streamed).
[[nodiscard]] std::vector<ImportCandidate> examineImports(
    const std::vector<ImportItem>& items, const StudioDatabase* database,
    const Parameters& parameters, const std::function<bool(int, int, const QString&)>& step,
    const std::function<void(ImportCandidate&)>& each = {});

/// Step 3: adds the candidates marked `add` to the database at `path` (its own
/// connection), one transaction each, in order. `step(done, total, name)`
/// before each, false stops; `committed(name, id)` after each commit. Returns
/// the ids added. Throws srs::Error naming the database or the scene.
std::vector<std::int64_t> commitImports(
    const QString& path, const std::vector<ImportCandidate>& candidates,
    const std::function<bool(int, int, const QString&)>& step,
    const std::function<void(const QString&, std::int64_t)>& committed);

}  // namespace srs::studio
