#pragma once
// Rank correlations of the spatial configuration (thesis sec 3.3.2, App. A).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace srs {

/// Average ranks (1-based); tied values share the mean of their ranks.
[[nodiscard]] std::vector<double> averageRanks(std::span<const double> values);

/// Σd² between the average ranks of x and y (the d² row of App. A Table A.1).
[[nodiscard]] double sumSquaredRankDifferences(std::span<const double> x,
                                               std::span<const double> y);

/// Spearman's ρ (eq 3.1) as Pearson's correlation of the average ranks, which
/// equals 1 - 6Σd²/(n³-n) without ties and stays correct with them. nullopt
/// when undefined: fewer than 2 values or a constant column. Throws
/// Error(BadInput) on different lengths or a NaN.
[[nodiscard]] std::optional<double> spearmanRho(std::span<const double> x,
                                                std::span<const double> y);

struct KendallResult {
    std::optional<double> tau;    ///< τ-b; nullopt when a column is constant or n < 2
    std::int64_t concordant = 0;  ///< P of eq 3.2
    std::int64_t discordant = 0;  ///< Q of eq 3.2
    std::int64_t tiedX = 0;       ///< pairs tied in x (n1, including those tied in both)
    std::int64_t tiedY = 0;       ///< pairs tied in y (n2, including those tied in both)
    std::int64_t tiedBoth = 0;    ///< pairs tied in x and y (n3)
    std::size_t n = 0;
};

/// Kendall's τ-b in O(n log n) (Knight 1966: sort by (x, y), count the
/// exchanges of a merge sort by y). Without ties τ-b = 2(P-Q)/(n(n-1)), the
/// thesis's τ (eq 3.2). Throws Error(BadInput) on different lengths or a NaN.
[[nodiscard]] KendallResult kendallTauB(std::span<const double> x, std::span<const double> y);

}  // namespace srs
