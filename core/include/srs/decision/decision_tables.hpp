#pragma once
// The three tables of a scene decision as files: Π_s (pi.csv, the format of
// match_statistics_csv.hpp), Δ_s (delta.csv), Ξ_s (xi.csv) and all of them with
// the decision and the parameters in one JSON document (decision.json).
#include <filesystem>
#include <string>
#include <string_view>

#include "srs/decision/decision_trace.hpp"

namespace srs {

/// Δ_s as CSV, one row per Δ_s entry in Δ_s order (decreasing G_c):
///   rank,pi_row,id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z,Gc
/// `rank` counts from 1; `pi_row` is the 1-based data row of the same
/// reference in Π_s (pi.csv line pi_row + 1, "row k" of the explanation).
/// The other cells are written as matchStatisticsToCsv writes them (an
/// unavailable dimension is an empty cell). An empty Δ_s gives the header only.
[[nodiscard]] std::string deltaToCsv(const DecisionTrace& trace);

/// Ξ_s as CSV, a header and one row:
///   N%Xi,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z
/// An inactive entry (NaN: a dimension outside the variant or unavailable, or
/// every entry when Δ_s is empty) is an empty cell, as in pi.csv.
[[nodiscard]] std::string xiToCsv(const DecisionTrace& trace);

/// One JSON object: everything DecisionTrace::toJson writes (pi, delta as ids,
/// xi as [N%Xi Sρx Sρy Sρz Kτx Kτy Kτz] with null for NaN, t_rank, D_t, D_min,
/// decision, match, explanation, ...) plus
///   "xi_columns": the names of the xi entries,
///   "delta_rows": the 1-based Π_s rows of Δ_s (as pi_row of delta.csv),
///   "parameters": `parametersJson` (the full Parameters JSON of the run); when
///                 empty, {"decision": ...} from the trace's decision parameters.
/// `contextJson`, when not empty, must be a JSON object; its members (test,
/// database, seed, ...) are added first. Throws Error(BadInput) for a
/// parametersJson or contextJson that does not parse.
[[nodiscard]] std::string decisionTablesToJson(const DecisionTrace& trace,
                                               std::string_view parametersJson = {},
                                               std::string_view contextJson = {}, int indent = 2);

struct DecisionTableFiles {
    std::filesystem::path pi, delta, xi, json;
};

/// Writes pi.csv, delta.csv, xi.csv and decision.json into `directory`
/// (created when missing). Throws Error(Io) naming the file that cannot be
/// written, Error(BadInput) as decisionTablesToJson.
DecisionTableFiles writeDecisionTables(const DecisionTrace& trace,
                                       const std::filesystem::path& directory,
                                       std::string_view parametersJson = {},
                                       std::string_view contextJson = {});

}  // namespace srs
