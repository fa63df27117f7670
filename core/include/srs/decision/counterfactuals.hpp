#pragma once
// Counterfactuals of a decision (issue 16): for each decision parameter, the
// value nearest its current one at which the decision flips, found exactly by
// re-deciding the same Π_s at every value where the decision can change (no
// re-encoding, no re-matching). The decision is piecewise constant in each
// parameter with breaks only at those values:
//   decision.d_min, decision.d_min_ambiguous   G_cand (eq 6.18 compares G_cand >= D_min);
//   decision.t_percent                          each row's N% (Δ_s keeps N% > t_%);
//   decision.n_top                              every integer 1 .. |Π_s|;
//   decision.t_rank_cap                         every ρ and τ of Π_s and the medians of
//                                               Σ_ρΔ, Λ_τΔ (t_rank = min(median, cap)).
// Each break b is tried at b and at the neighbouring doubles on both sides.
// Parameters that need re-matching (features.d_ratio, features.ransac_min_points)
// are not covered here.
#include <optional>
#include <string>
#include <vector>

#include "srs/decision/decision_trace.hpp"

namespace srs {

struct Counterfactual {
    std::string parameter;  ///< dotted key of `srs params --list`
    double current = 0.0;
    std::optional<double> flipAt;  ///< nearest value that flips the decision; none in range
    SceneDecision decisionAfter = SceneDecision::Reject;  ///< the decision at flipAt
    std::string matchAfter;  ///< the accepted reference at flipAt (empty: none)
};

/// The counterfactuals of `trace` (decided by decideScene with trace.parameters
/// and trace.variant). Empty for SimpSRS and an empty Π_s.
[[nodiscard]] std::vector<Counterfactual> decisionCounterfactuals(const DecisionTrace& trace);

/// `parameters` with the counterfactual's parameter set to `value`.
[[nodiscard]] DecisionParameters withParameter(DecisionParameters parameters,
                                               const std::string& key, double value);

}  // namespace srs
