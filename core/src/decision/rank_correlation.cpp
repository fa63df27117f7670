#include "srs/decision/rank_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "srs/error.hpp"

namespace srs {

namespace {

void checkInputs(std::span<const double> x, std::span<const double> y, const char* what) {
    if (x.size() != y.size())
        throwBadInput(std::string(what) + ": columns of different lengths (" +
                      std::to_string(x.size()) + " and " + std::to_string(y.size()) + ")");
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (std::isnan(x[i]) || std::isnan(y[i]))
            throwBadInput(std::string(what) + ": NaN at row " + std::to_string(i));
    }
}

std::int64_t tiedPairsInRuns(const std::vector<double>& sorted) {
    std::int64_t pairs = 0;
    std::size_t i = 0;
    while (i < sorted.size()) {
        std::size_t j = i + 1;
        while (j < sorted.size() && sorted[j] == sorted[i])
            ++j;
        const auto t = static_cast<std::int64_t>(j - i);
        pairs += t * (t - 1) / 2;
        i = j;
    }
    return pairs;
}

// Stable merge sort of v; returns the number of exchanges (inversions).
std::int64_t mergeSortCountingExchanges(std::vector<double>& v, std::vector<double>& buffer) {
    const std::size_t n = v.size();
    std::int64_t exchanges = 0;
    buffer.resize(n);
    for (std::size_t width = 1; width < n; width *= 2) {
        for (std::size_t lo = 0; lo < n; lo += 2 * width) {
            const std::size_t mid = std::min(lo + width, n);
            const std::size_t hi = std::min(lo + 2 * width, n);
            std::size_t i = lo, j = mid, k = lo;
            while (i < mid && j < hi) {
                if (v[j] < v[i]) {
                    exchanges += static_cast<std::int64_t>(mid - i);
                    buffer[k++] = v[j++];
                } else {
                    buffer[k++] = v[i++];
                }
            }
            while (i < mid)
                buffer[k++] = v[i++];
            while (j < hi)
                buffer[k++] = v[j++];
        }
        v.swap(buffer);
    }
    return exchanges;
}

}  // namespace

std::vector<double> averageRanks(std::span<const double> values) {
    const std::size_t n = values.size();
    // sort (value, index) pairs held contiguously: no indirection in the comparisons
    std::vector<std::pair<double, std::size_t>> sorted(n);
    for (std::size_t i = 0; i < n; ++i)
        sorted[i] = {values[i], i};
    std::sort(sorted.begin(), sorted.end());
    std::vector<double> ranks(n);
    std::size_t i = 0;
    while (i < n) {
        std::size_t j = i + 1;
        while (j < n && sorted[j].first == sorted[i].first)
            ++j;
        // ranks i+1 .. j share their mean
        const double mean = 0.5 * static_cast<double>(i + 1 + j);
        for (std::size_t k = i; k < j; ++k)
            ranks[sorted[k].second] = mean;
        i = j;
    }
    return ranks;
}

double sumSquaredRankDifferences(std::span<const double> x, std::span<const double> y) {
    checkInputs(x, y, "Spearman's rho");
    const auto rx = averageRanks(x);
    const auto ry = averageRanks(y);
    double sum = 0.0;
    for (std::size_t i = 0; i < rx.size(); ++i)
        sum += (rx[i] - ry[i]) * (rx[i] - ry[i]);
    return sum;
}

std::optional<double> spearmanRho(std::span<const double> x, std::span<const double> y) {
    checkInputs(x, y, "Spearman's rho");
    const std::size_t n = x.size();
    if (n < 2)
        return std::nullopt;
    const auto rx = averageRanks(x);
    const auto ry = averageRanks(y);
    const double mean = 0.5 * static_cast<double>(n + 1);  // mean of average ranks is exact
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dx = rx[i] - mean;
        const double dy = ry[i] - mean;
        sxy += dx * dy;
        sxx += dx * dx;
        syy += dy * dy;
    }
    if (sxx == 0.0 || syy == 0.0)
        return std::nullopt;
    return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

KendallResult kendallTauB(std::span<const double> x, std::span<const double> y) {
    checkInputs(x, y, "Kendall's tau");
    KendallResult r;
    const std::size_t n = x.size();
    r.n = n;
    if (n < 2)
        return r;
    std::vector<std::pair<double, double>> pairs(n);
    for (std::size_t i = 0; i < n; ++i)
        pairs[i] = {x[i], y[i]};
    std::sort(pairs.begin(), pairs.end());  // lexicographic: by x, then y
    std::vector<double> xs(n), ys(n);
    for (std::size_t i = 0; i < n; ++i) {
        xs[i] = pairs[i].first;
        ys[i] = pairs[i].second;
    }
    r.tiedX = tiedPairsInRuns(xs);
    // pairs tied in both: runs of equal (x, y) in the lexicographic order
    {
        std::size_t i = 0;
        while (i < n) {
            std::size_t j = i + 1;
            while (j < n && xs[j] == xs[i] && ys[j] == ys[i])
                ++j;
            const auto t = static_cast<std::int64_t>(j - i);
            r.tiedBoth += t * (t - 1) / 2;
            i = j;
        }
    }
    std::vector<double> buffer;
    r.discordant = mergeSortCountingExchanges(ys, buffer);  // ys is now sorted
    r.tiedY = tiedPairsInRuns(ys);
    const auto n0 = static_cast<std::int64_t>(n) * static_cast<std::int64_t>(n - 1) / 2;
    r.concordant = n0 - r.tiedX - r.tiedY + r.tiedBoth - r.discordant;
    const auto denomX = static_cast<double>(n0 - r.tiedX);
    const auto denomY = static_cast<double>(n0 - r.tiedY);
    if (denomX <= 0.0 || denomY <= 0.0)
        return r;
    r.tau = std::clamp(
        static_cast<double>(r.concordant - r.discordant) / std::sqrt(denomX * denomY), -1.0, 1.0);
    return r;
}

}  // namespace srs
