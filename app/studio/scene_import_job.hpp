#pragma once
// Importing reference scenes into a database, in three steps:
// the controllers of srs/session/import_review.hpp (examine, then commit) over the
// studio's open database; this file turns what the user picked (files, a folder,
// a manifest, a drop) into their import items.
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
#include "srs/session/import_review.hpp"
#include "studio_database.hpp"

namespace srs::studio {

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

/// The database's references for the import review (srs/session/import_review.hpp),
/// from the studio's open database: its cached cells, or its shortlist when large.
class StudioImportReferences final : public ImportReferences {
  public:
    explicit StudioImportReferences(const StudioDatabase& database) : database_(database) {}
    [[nodiscard]] std::vector<std::string> sceneNames() const override;
    [[nodiscard]] std::vector<IndexedReference> referencesFor(
        const SceneCell& test, const Parameters& parameters) const override;

  private:
    const StudioDatabase& database_;
};

}  // namespace srs::studio
