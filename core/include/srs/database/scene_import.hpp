#pragma once
// Encoding frames into database entries (`srs db add`, the studio's import,
// the demo database) and reading a database back as query references.
#include <filesystem>
#include <string>
#include <vector>

#include "srs/database/database_calibration.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/decision_calibration.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace srs {

/// Encodes f1[, f2] into a database entry (thumbnail included; frame paths
/// made absolute). Throws Error naming the file for a missing or corrupt
/// frame, Error(BadInput) for frames of different sizes or not 1-2 frames.
[[nodiscard]] NewScene encodeNewScene(const std::string& name, const std::string& place,
                                      const std::vector<std::filesystem::path>& frames,
                                      const std::vector<std::string>& tags,
                                      const Parameters& parameters,
                                      const EncodingOptions& options = {});
/// The scene as encodeScene made it, for callers that keep the encoding too.
[[nodiscard]] NewScene newSceneOf(const std::string& name, const std::string& place,
                                  const SceneCapture& capture, const SceneCell& cell,
                                  const std::vector<std::string>& tags,
                                  const Parameters& parameters);

/// A stored scene as a NewScene again (to re-add it: undoing a removal).
[[nodiscard]] NewScene newSceneOf(const SceneRecord& record);

/// Every scene of a database as query references. A scene whose row or Scene
/// cell is damaged is left out when `skipped` is given (each gets a sentence
/// naming it and the damage), and throws Error(Corrupt) naming it otherwise.
/// `ids`, if given, gets each returned reference's database id.
[[nodiscard]] std::vector<ReferenceScene> loadReferences(
    const ReferenceDatabase& db, std::vector<std::string>* skipped = nullptr,
    std::vector<std::int64_t>* ids = nullptr);

}  // namespace srs
