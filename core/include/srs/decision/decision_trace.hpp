#pragma once
// Everything the scene decision (eq 6.8-6.18) computed, and why it decided.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "srs/decision/match_statistics.hpp"
#include "srs/parameters/decision_parameters.hpp"
#include "srs/variant.hpp"

namespace srs {

enum class SceneDecision { Accept, Reject };

/// The Threshold vector Ξ_s (eq 6.11): [N%Ξ Sρx Sρy Sρz Kτx Kτy Kτz]; NaN where inactive.
struct ThresholdVector {
    double nPercent = 0.0;
    std::array<double, 3> rho{};
    std::array<double, 3> tau{};
};

/// How one rank-correlation entry of Ξ_s was obtained (eq 6.17).
struct ThresholdEntry {
    bool active = false;             ///< the dimension enters D_t
    std::vector<std::size_t> above;  ///< Π_s indices of the Δ_s rows above t_rank
    bool fallback = false;           ///< no entry above t_rank: median of all Δ_s rows
};

struct DecisionTrace {
    Variant variant;
    DecisionParameters parameters;
    std::vector<MatchStatisticRow> pi;     ///< Π_s; G_c recomputed under the variant's mask
    std::optional<std::size_t> candidate;  ///< row of G_cand (eq 6.9); none for an empty Π_s
    double gCand = 0.0;
    std::vector<std::size_t> percentPassed;  ///< rows with N% > t_% (sec 6.2.2 step 1)
    std::vector<std::size_t> topGc;          ///< the N_top largest G_c (step 2)
    std::vector<std::size_t> delta;          ///< Δ_s = both (step 3), by decreasing G_c
    bool candidateInDelta = false;
    bool ambiguous = false;  ///< Δ_s empty (sec 6.2.4)
    ThresholdVector xi;      ///< Ξ_s
    double tRankRho = 0.0;   ///< threshold used on the Spearman columns
    double tRankTau = 0.0;   ///< threshold used on the Kendall columns
    double medianRho = 0.0;  ///< med(Σ_ρΔ) (eq 6.16)
    double medianTau = 0.0;  ///< med(Λ_τΔ)
    std::array<ThresholdEntry, 3> rhoEntries;
    std::array<ThresholdEntry, 3> tauEntries;
    double dT = 0.0;                                 ///< D_t (eq 6.12); G_cand when ambiguous
    double dMinUsed = 0.0;                           ///< D_min, or D*_min when ambiguous
    SceneDecision decision = SceneDecision::Reject;  ///< D_f (eq 6.18)
    /// Where the decision parameters came from when not the fixed ones (e.g. the
    /// database calibration: "D*_min = 0.008: 1 of 132 cross-place comparisons ...");
    /// printed before the explanation.
    std::vector<std::string> notes;

    /// t_rank as the thesis reports it: the smaller of the two thresholds.
    [[nodiscard]] double tRank() const { return tRankRho < tRankTau ? tRankRho : tRankTau; }
    [[nodiscard]] bool accepted() const { return decision == SceneDecision::Accept; }
    /// The accepted reference, or nullptr.
    [[nodiscard]] const MatchStatisticRow* match() const;
    /// The decision in words, in the manner of thesis Appendix C.
    [[nodiscard]] std::string explanation() const;
    /// One JSON object: pi, delta, xi, t_rank, D_t, D_min, ambiguous, decision,
    /// match, explanation, ... and the decision parameters.
    [[nodiscard]] std::string toJson(int indent = 2) const;
};

[[nodiscard]] const char* toString(SceneDecision d);

}  // namespace srs
