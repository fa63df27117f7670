#pragma once
// Weighted rank correlations for the weighted configuration coefficient G_cw (thesis
// sec 8.3, eq 8.1: "the weighted means of the rank correlations computed by assigning
// different weights to keypoint matches"). The thesis names them but does not define
// them; the definitions here, chosen so that equal weights give back eq 3.1 and 3.2
// exactly:
//
//  - weighted Spearman ρ_w: the weighted Pearson correlation of the average ranks
//    (ranks as in averageRanks, unweighted),
//      ρ_w = Σ w_i (r_i − r̄)(s_i − s̄) / √(Σ w_i (r_i − r̄)² · Σ w_i (s_i − s̄)²),
//    r̄ = Σ w_i r_i / Σ w_i (the usual weighted Pearson form applied to ranks);
//  - weighted Kendall τ_w (τ-b form): every pair i < j weighs w_i·w_j,
//      τ_w = (P_w − Q_w) / √((T − X_w)(T − Y_w)),
//    P_w, Q_w the weight of the concordant and discordant pairs, T the weight of all
//    pairs, X_w and Y_w of the pairs tied in x and in y. This is Vigna's weighted τ
//    ("A weighted correlation index for rankings with ties", WWW 2015, eq. for τ_w
//    with a multiplicative pair weight), which reduces to τ-b for equal weights.
//
// A pair with a zero weight takes no part. Both are nullopt when undefined: fewer than
// two values of positive weight, or a column constant over them. O(n log n) for ρ_w,
// O(n²) for τ_w (n is the number of matches of one comparison: hundreds).
#include <optional>
#include <span>

namespace srs {

/// ρ_w; throws Error(BadInput) on columns of different lengths, a NaN, or a weight
/// that is negative or not finite.
[[nodiscard]] std::optional<double> weightedSpearmanRho(std::span<const double> x,
                                                        std::span<const double> y,
                                                        std::span<const double> weights);

/// τ_w (τ-b form); the same errors.
[[nodiscard]] std::optional<double> weightedKendallTau(std::span<const double> x,
                                                       std::span<const double> y,
                                                       std::span<const double> weights);

}  // namespace srs
