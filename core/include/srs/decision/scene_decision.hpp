#pragma once
// The scene decision (thesis sec 6.2): candidate, Δ_s, Ξ_s, D_t, D_f.
#include <vector>

#include "srs/decision/decision_trace.hpp"
#include "srs/decision/match_statistics.hpp"
#include "srs/parameters/decision_parameters.hpp"
#include "srs/variant.hpp"

namespace srs {

/// Decides a test scene from its Π_s (one row per reference scene).
///  - SRS rule (default): candidate = largest G_c (ties: the first row);
///    Δ_s = rows with N% > t_% among the N_top largest G_c; N%Ξ by eq 6.14;
///    t_rank by parameters.tRankRule capped at tRankCap; each Ξ_s entry the
///    median of its Δ_s column's entries > t_rank (none: the median of the
///    whole column); D_t by eq 6.12; ACCEPT iff G_cand ≥ D_min and ≥ D_t.
///    Δ_s empty: ambiguous, D_t = G_cand, D_min raised to D*_min.
///  - SimpSRS@p: candidate = largest N% (the rank correlations are ignored);
///    ACCEPT iff N%cand > p.
/// G_c is recomputed for every row under the variant's dimension mask.
/// An empty Π_s gives REJECT with no candidate. The BoW rule throws.
[[nodiscard]] DecisionTrace decideScene(std::vector<MatchStatisticRow> pi,
                                        const DecisionParameters& parameters,
                                        const Variant& variant = Variant{});

}  // namespace srs
