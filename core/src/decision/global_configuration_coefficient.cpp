#include "srs/decision/global_configuration_coefficient.hpp"

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "srs/decision/rank_correlation.hpp"
#include "srs/decision/weighted_rank_correlation.hpp"
#include "srs/error.hpp"

namespace srs {

namespace {

/// A Π_s row's identity and counts, its correlations not yet set.
MatchStatisticRow newRow(std::string referenceId, const DimensionMask& available,
                         std::size_t matches, std::size_t testKeypoints) {
    MatchStatisticRow row;
    row.referenceId = std::move(referenceId);
    row.place = row.referenceId;
    row.available = available;
    row.matches = matches;
    row.testKeypoints = testKeypoints;
    return row;
}

/// ρ and τ per dimension with `correlate(i)` (which returns them for dimension i), over the
/// available dimensions of at least `minimum` values (`sizes`), then G over them (eq 6.3):
/// an undefined correlation counts 0 and is flagged.
template <class Correlate>
void setCorrelations(MatchStatisticRow& row, const std::array<std::size_t, 3>& sizes,
                     std::size_t minimum, Correlate correlate) {
    for (std::size_t i = 0; i < 3; ++i) {
        row.rhoDefined[i] = false;
        row.tauDefined[i] = false;
        row.rho[i] = 0.0;
        row.tau[i] = 0.0;
        if (!row.available[i] || sizes[i] < minimum)
            continue;
        const auto [rho, tau] = correlate(i);
        if (rho) {
            row.rho[i] = *rho;
            row.rhoDefined[i] = true;
        }
        if (tau) {
            row.tau[i] = *tau;
            row.tauDefined[i] = true;
        }
    }
    row.gc = configurationScore(row.nPercent, row.rho, row.tau, row.available);
}

}  // namespace

MatchStatisticRow globalConfigurationCoefficient(const MatchingMatrix& matches,
                                                 std::size_t testKeypoints,
                                                 const DimensionMask& available,
                                                 const DecisionParameters& parameters,
                                                 std::string referenceId) {
    MatchStatisticRow row =
        newRow(std::move(referenceId), available, matches.rows.size(), testKeypoints);
    if (testKeypoints == 0) {
        if (!matches.rows.empty())
            throwBadInput("G_c: " + std::to_string(matches.rows.size()) +
                          " matches but the test scene has no keypoints");
    } else {
        if (matches.rows.size() > testKeypoints)
            throwBadInput("G_c: more matches (" + std::to_string(matches.rows.size()) +
                          ") than test keypoints (" + std::to_string(testKeypoints) + ")");
        row.nPercent = 100.0 * static_cast<double>(matches.rows.size()) /
                       static_cast<double>(testKeypoints);  // eq 6.4
    }
    const std::size_t n = matches.rows.size();
    std::array<std::vector<double>, 3> first, second;
    for (auto& v : first)
        v.reserve(n);
    for (auto& v : second)
        v.reserve(n);
    for (const auto& m : matches.rows) {
        first[0].push_back(m.x1);
        first[1].push_back(m.y1);
        second[0].push_back(m.x2);
        second[1].push_back(m.y2);
        // z only over the pairs whose depths are both known (a keypoint kept
        // with an unreliable flow has d_prox NaN, depth.keep_unreliable_without_depth)
        if (std::isfinite(m.d1) && std::isfinite(m.d2)) {
            first[2].push_back(m.d1);
            second[2].push_back(m.d2);
        }
    }
    setCorrelations(row, {first[0].size(), first[1].size(), first[2].size()},
                    static_cast<std::size_t>(parameters.minMatchesForCorrelation),
                    [&](std::size_t i) {
                        return std::pair{spearmanRho(first[i], second[i]),       // eq 6.6
                                         kendallTauB(first[i], second[i]).tau};  // eq 6.7
                    });
    return row;
}

MatchStatisticRow weightedGlobalConfigurationCoefficient(
    const MatchingMatrix& matches, std::span<const double> weights, double testWeight,
    std::size_t testKeypoints, const DimensionMask& available, const DecisionParameters& parameters,
    std::string referenceId) {
    if (weights.size() != matches.rows.size())
        throwBadInput("G_cw: " + std::to_string(weights.size()) + " weights for " +
                      std::to_string(matches.rows.size()) + " matches");
    double matched = 0;
    for (const double w : weights) {
        if (!std::isfinite(w) || w < 0)
            throwBadInput("G_cw: a match weight of " + std::to_string(w) +
                          " (weights are finite and not negative)");
        matched += w;
    }
    if (!std::isfinite(testWeight) || testWeight < 0 || matched > testWeight * (1 + 1e-12))
        throwBadInput("G_cw: the matches weigh " + std::to_string(matched) + ", the test " +
                      std::to_string(testWeight));
    MatchStatisticRow row =
        newRow(std::move(referenceId), available, matches.rows.size(), testKeypoints);
    row.nPercent = testWeight > 0 ? 100.0 * matched / testWeight : 0.0;  // N%_w
    std::array<std::vector<double>, 3> first, second, weight;
    for (std::size_t k = 0; k < matches.rows.size(); ++k) {
        const auto& m = matches.rows[k];
        if (weights[k] == 0)
            continue;  // takes no part
        for (int i = 0; i < 2; ++i)
            weight[static_cast<std::size_t>(i)].push_back(weights[k]);
        first[0].push_back(m.x1);
        first[1].push_back(m.y1);
        second[0].push_back(m.x2);
        second[1].push_back(m.y2);
        if (std::isfinite(m.d1) && std::isfinite(m.d2)) {  // z over the known depths
            first[2].push_back(m.d1);
            second[2].push_back(m.d2);
            weight[2].push_back(weights[k]);
        }
    }
    setCorrelations(row, {first[0].size(), first[1].size(), first[2].size()},
                    static_cast<std::size_t>(parameters.minMatchesForCorrelation),
                    [&](std::size_t i) {
                        return std::pair{weightedSpearmanRho(first[i], second[i], weight[i]),
                                         weightedKendallTau(first[i], second[i], weight[i])};
                    });  // eq 8.1
    return row;
}

}  // namespace srs
