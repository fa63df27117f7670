#pragma once
// The Global Configuration Coefficient G_c (eq 6.3-6.7).
#include <cstddef>
#include <span>
#include <string>

#include "srs/decision/match_statistics.hpp"
#include "srs/decision/matching_matrix.hpp"
#include "srs/parameters/decision_parameters.hpp"

namespace srs {

/// Computes a Π_s row from the Matching matrix of a test scene against one
/// reference. N%test = 100·N_match/N_1d (eq 6.4); ρ and τ per dimension on
/// (x1,x2), (y1,y2), (d1,d2) (eq 6.6, 6.7); G_c = N%/200·(S̄ρ + K̄τ) (eq 6.3).
///
/// Settled ambiguities (SPEC §6.3, docs/decision.md):
///  - fewer than minMatchesForCorrelation matches, or a constant column: the
///    correlation is undefined, counts 0 in the means and is flagged;
///  - an unavailable dimension (single-frame scene: no z) is left out of the
///    means (they run over x and y only);
///  - negative correlations are not clipped (App. C.2).
[[nodiscard]] MatchStatisticRow globalConfigurationCoefficient(const MatchingMatrix& matches,
                                                               std::size_t testKeypoints,
                                                               const DimensionMask& available,
                                                               const DecisionParameters& parameters,
                                                               std::string referenceId = {});

/// G_cw (thesis sec 8.3, eq 8.1): G_c with a weight per match. `weights[i]` (≥ 0) is
/// the weight of match i (e.g. its test keypoint's saliency S_dm) and `testWeight` the
/// weight of all the test's keypoints, so that N%_w = 100·Σ weights / testWeight (the
/// share of the test's weight that found a match); ρ and τ are weightedSpearmanRho and
/// weightedKendallTau (weighted_rank_correlation.hpp); G_cw = N%_w/200·(S̄ρw + K̄τw). The
/// same settled ambiguities as globalConfigurationCoefficient (fewer than
/// minMatchesForCorrelation matches of positive weight: undefined, 0 in the means). With
/// every weight 1 and testWeight = N_1d it equals globalConfigurationCoefficient.
/// Throws Error(BadInput) for a weight per match missing, a negative weight, or matches
/// weighing more than the test.
[[nodiscard]] MatchStatisticRow weightedGlobalConfigurationCoefficient(
    const MatchingMatrix& matches, std::span<const double> weights, double testWeight,
    std::size_t testKeypoints, const DimensionMask& available, const DecisionParameters& parameters,
    std::string referenceId = {});

}  // namespace srs
