#pragma once
// An open reference database as the studio's views share it: the scene
// summaries, thumbnails and the Scene cells as query references, read once
// in the GUI thread and then only read (safe to share with workers).
#include <QImage>
#include <QString>
#include <memory>
#include <vector>

#include "srs/database/reference_database.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"

namespace srs::studio {

struct StudioDatabase {
    QString path;
    std::vector<SceneSummary> scenes;
    std::vector<QImage> thumbnails;           ///< per scene
    std::vector<std::string> parametersJson;  ///< per scene, the encoding's parameters
    std::vector<ReferenceScene> references;   ///< per scene, for queries

    [[nodiscard]] int indexOf(const QString& name) const;
    /// The parameters of scene `index`'s encoding (the defaults when unreadable).
    [[nodiscard]] Parameters parameters(int index) const;
};

/// Opens and reads a database; throws srs::Error naming the file (missing,
/// damaged, foreign).
[[nodiscard]] std::shared_ptr<const StudioDatabase> loadStudioDatabase(const QString& path);

}  // namespace srs::studio
