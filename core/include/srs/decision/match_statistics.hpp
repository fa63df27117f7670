#pragma once
// A row of the Match statistic matrix Π_s (eq 6.8):
// [N%test Sρx Sρy Sρz Kτx Kτy Kτz G_c].
#include <array>
#include <cstddef>
#include <string>

#include "srs/variant.hpp"

namespace srs {

struct MatchStatisticRow {
    std::string referenceId;
    std::string place;            ///< the place the reference shows (default: its id)
    double nPercent = 0.0;        ///< N%test (eq 6.4)
    std::array<double, 3> rho{};  ///< S_ρ^x, S_ρ^y, S_ρ^z (eq 6.6); 0 when undefined
    std::array<double, 3> tau{};  ///< K_τ^x, K_τ^y, K_τ^z (eq 6.7); 0 when undefined
    std::array<bool, 3> rhoDefined{true, true, true};  ///< false: < 3 matches or constant column
    std::array<bool, 3> tauDefined{true, true, true};
    DimensionMask available{true, true, true};  ///< z is unavailable for single-frame scenes
    double gc = 0.0;                            ///< G_c (eq 6.3) over the available dimensions
    std::size_t matches = 0;                    ///< N_match (0 when the row was read from a table)
    std::size_t testKeypoints = 0;              ///< N_1d
};

/// The dimensions that enter the means: available in the row and enabled by the variant.
[[nodiscard]] DimensionMask activeDimensions(const MatchStatisticRow& row,
                                             const DimensionMask& variantMask);

/// N%/200 × (mean ρ + mean τ) over the active dimensions (eq 6.3 for a Π_s row,
/// eq 6.12 for Ξ_s). 0 when no dimension is active.
[[nodiscard]] double configurationScore(double nPercent, const std::array<double, 3>& rho,
                                        const std::array<double, 3>& tau,
                                        const DimensionMask& active);

}  // namespace srs
