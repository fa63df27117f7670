#include "srs/decision/match_statistics.hpp"

namespace srs {

DimensionMask activeDimensions(const MatchStatisticRow& row, const DimensionMask& variantMask) {
    return {row.available[0] && variantMask[0], row.available[1] && variantMask[1],
            row.available[2] && variantMask[2]};
}

double configurationScore(double nPercent, const std::array<double, 3>& rho,
                          const std::array<double, 3>& tau, const DimensionMask& active) {
    double sumRho = 0.0, sumTau = 0.0;
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        if (!active[i])
            continue;
        sumRho += rho[i];
        sumTau += tau[i];
        ++count;
    }
    if (count == 0)
        return 0.0;
    return nPercent / 200.0 * (sumRho / count + sumTau / count);
}

}  // namespace srs
