#include "srs/decision/weighted_rank_correlation.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "srs/decision/rank_correlation.hpp"
#include "srs/error.hpp"

namespace srs {

namespace {

void checkWeightedInputs(std::span<const double> x, std::span<const double> y,
                         std::span<const double> w, const char* what) {
    if (x.size() != y.size() || x.size() != w.size())
        throwBadInput(std::string(what) + ": columns of different lengths (" +
                      std::to_string(x.size()) + ", " + std::to_string(y.size()) + " and " +
                      std::to_string(w.size()) + " weights)");
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (std::isnan(x[i]) || std::isnan(y[i]))
            throwBadInput(std::string(what) + ": NaN at row " + std::to_string(i));
        if (!std::isfinite(w[i]) || w[i] < 0)
            throwBadInput(std::string(what) + ": weight " + std::to_string(w[i]) + " at row " +
                          std::to_string(i) + " (weights are finite and not negative)");
    }
}

int positiveWeights(std::span<const double> w) {
    int n = 0;
    for (const double v : w)
        n += v > 0 ? 1 : 0;
    return n;
}

/// True when every value of positive weight is the same (the column carries no order).
bool constantOverPositiveWeights(const std::vector<double>& v, std::span<const double> w) {
    std::optional<double> first;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (w[i] == 0)
            continue;
        if (!first)
            first = v[i];
        else if (v[i] != *first)
            return false;
    }
    return true;
}

}  // namespace

std::optional<double> weightedSpearmanRho(std::span<const double> x, std::span<const double> y,
                                          std::span<const double> weights) {
    checkWeightedInputs(x, y, weights, "weighted Spearman rho");
    if (positiveWeights(weights) < 2)
        return std::nullopt;
    const std::vector<double> r = averageRanks(x);
    const std::vector<double> s = averageRanks(y);
    double total = 0, rMean = 0, sMean = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        total += weights[i];
        rMean += weights[i] * r[i];
        sMean += weights[i] * s[i];
    }
    rMean /= total;
    sMean /= total;
    double rs = 0, rr = 0, ss = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        const double dr = r[i] - rMean, ds = s[i] - sMean;
        rs += weights[i] * dr * ds;
        rr += weights[i] * dr * dr;
        ss += weights[i] * ds * ds;
    }
    if (constantOverPositiveWeights(r, weights) || constantOverPositiveWeights(s, weights))
        return std::nullopt;
    return rs / std::sqrt(rr * ss);
}

std::optional<double> weightedKendallTau(std::span<const double> x, std::span<const double> y,
                                         std::span<const double> weights) {
    checkWeightedInputs(x, y, weights, "weighted Kendall tau");
    if (positiveWeights(weights) < 2)
        return std::nullopt;
    double concordant = 0, discordant = 0, all = 0, tiedX = 0, tiedY = 0;
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (weights[i] == 0)
            continue;
        for (std::size_t j = i + 1; j < n; ++j) {
            const double w = weights[i] * weights[j];
            if (w == 0)
                continue;
            all += w;
            const double dx = x[i] - x[j], dy = y[i] - y[j];
            if (dx == 0)
                tiedX += w;
            if (dy == 0)
                tiedY += w;
            if (dx == 0 || dy == 0)
                continue;
            ((dx > 0) == (dy > 0) ? concordant : discordant) += w;
        }
    }
    const double denominator = std::sqrt((all - tiedX) * (all - tiedY));
    if (!(denominator > 0))
        return std::nullopt;
    return (concordant - discordant) / denominator;
}

}  // namespace srs
