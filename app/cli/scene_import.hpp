#pragma once
// Encoding frames into database entries, shared by `srs db add` and `srs evaluate`.
#include <filesystem>
#include <string>
#include <vector>

#include "srs/database/reference_database.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"

namespace srs::cli {

/// Encodes f1[, f2] into a database entry (thumbnail included).
[[nodiscard]] NewScene encodeNewScene(const std::string& name, const std::string& place,
                                      const std::vector<std::filesystem::path>& frames,
                                      const std::vector<std::string>& tags, const Parameters& parameters);

/// Every scene of a database as query references.
[[nodiscard]] std::vector<ReferenceScene> loadReferences(const ReferenceDatabase& db);

}  // namespace srs::cli
