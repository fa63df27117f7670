#pragma once
// Π_s as a CSV table: header id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z[,Gc].
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "srs/decision/match_statistics.hpp"

namespace srs {

struct MatchStatisticsTable {
    std::vector<MatchStatisticRow> rows;         ///< gc recomputed by eq 6.3
    std::vector<std::optional<double>> givenGc;  ///< the Gc column when present
};

/// Parses a Π_s table. A given Gc must agree with eq 6.3 recomputed from the
/// row within the rounding of the printed numbers (half a unit in the last
/// printed digit of Gc, plus the effect of the rounding of N%, ρ and τ).
/// Throws Error(BadInput) naming source, line and column: wrong header, wrong
/// number of cells, a non-number, NaN or infinity, N% outside [0, 100], a
/// correlation outside [-1, 1], a duplicate id, an inconsistent Gc, no rows.
[[nodiscard]] MatchStatisticsTable parseMatchStatisticsCsv(std::string_view text,
                                                           std::string_view source);
[[nodiscard]] MatchStatisticsTable readMatchStatisticsCsv(const std::filesystem::path& file);

/// Writes rows in the same format (with Gc); unavailable dimensions are empty cells.
[[nodiscard]] std::string matchStatisticsToCsv(const std::vector<MatchStatisticRow>& rows);

}  // namespace srs
