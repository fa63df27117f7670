// Rank correlations against thesis Appendix A and against O(n²) brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "srs/decision/rank_correlation.hpp"
#include "srs/error.hpp"

namespace {

// O(n²) references written from the definitions, independent of the implementation.
struct BruteKendall {
    long long concordant = 0, discordant = 0, tiedX = 0, tiedY = 0;
    double tauB = 0;
    bool defined = false;
};

BruteKendall bruteKendall(const std::vector<double>& x, const std::vector<double>& y) {
    BruteKendall b;
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const double dx = x[i] - x[j], dy = y[i] - y[j];
            if (dx == 0)
                ++b.tiedX;
            if (dy == 0)
                ++b.tiedY;
            if (dx == 0 || dy == 0)
                continue;
            if ((dx > 0) == (dy > 0))
                ++b.concordant;
            else
                ++b.discordant;
        }
    }
    const double n0 = static_cast<double>(n) * static_cast<double>(n - 1) / 2.0;
    const double den =
        std::sqrt((n0 - static_cast<double>(b.tiedX)) * (n0 - static_cast<double>(b.tiedY)));
    if (n >= 2 && den > 0) {
        b.defined = true;
        b.tauB = static_cast<double>(b.concordant - b.discordant) / den;
    }
    return b;
}

std::vector<double> bruteRanks(const std::vector<double>& v) {
    std::vector<double> r(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        double less = 0, equal = 0;
        for (double w : v) {
            if (w < v[i])
                ++less;
            if (w == v[i])
                ++equal;
        }
        r[i] = less + (equal + 1.0) / 2.0;
    }
    return r;
}

std::optional<double> bruteSpearman(const std::vector<double>& x, const std::vector<double>& y) {
    const auto rx = bruteRanks(x), ry = bruteRanks(y);
    const double n = static_cast<double>(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mx += rx[i] / n;
        my += ry[i] / n;
    }
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (rx[i] - mx) * (ry[i] - my);
        sxx += (rx[i] - mx) * (rx[i] - mx);
        syy += (ry[i] - my) * (ry[i] - my);
    }
    if (x.size() < 2 || sxx == 0 || syy == 0)
        return std::nullopt;
    return sxy / std::sqrt(sxx * syy);
}

const std::vector<double> kA = {7, 4, 3, 10, 6, 2, 9, 8, 1, 5};
const std::vector<double> kB = {5, 7, 3, 10, 1, 9, 6, 2, 8, 4};

}  // namespace

TEST(RankCorrelation, AppendixA2SpearmanSumOfSquaredDifferences) {
    EXPECT_DOUBLE_EQ(srs::sumSquaredRankDifferences(kA, kB), 182.0);
    const auto rho = srs::spearmanRho(kA, kB);
    ASSERT_TRUE(rho.has_value());
    // eq 3.1: 1 - 6·182/(10³ - 10) = -0.10303...; the thesis prints -0.103
    EXPECT_NEAR(*rho, 1.0 - 6.0 * 182.0 / 990.0, 1e-12);
    EXPECT_NEAR(*rho, -0.103, 0.0005);
}

TEST(RankCorrelation, AppendixA3KendallConcordantAndDiscordantPairs) {
    const auto k = srs::kendallTauB(kA, kB);
    EXPECT_EQ(k.concordant, 21);  // P
    EXPECT_EQ(k.discordant, 24);  // Q
    ASSERT_TRUE(k.tau.has_value());
    // eq 3.2: 4P/(n(n-1)) - 1 = 84/90 - 1 = -0.0667; the thesis prints -0.067
    EXPECT_NEAR(*k.tau, 4.0 * 21.0 / 90.0 - 1.0, 1e-12);
    EXPECT_NEAR(*k.tau, -0.067, 0.0005);
}

TEST(RankCorrelation, PerfectAgreementAndReversal) {
    const std::vector<double> x = {1, 2, 3, 4, 5};
    const std::vector<double> rev = {50, 40, 30, 20, 10};
    EXPECT_DOUBLE_EQ(*srs::spearmanRho(x, x), 1.0);
    EXPECT_DOUBLE_EQ(*srs::kendallTauB(x, x).tau, 1.0);
    EXPECT_DOUBLE_EQ(*srs::spearmanRho(x, rev), -1.0);
    EXPECT_DOUBLE_EQ(*srs::kendallTauB(x, rev).tau, -1.0);
}

TEST(RankCorrelation, UndefinedForConstantColumnOrTooFewValues) {
    const std::vector<double> x = {1, 2, 3, 4};
    const std::vector<double> c = {2, 2, 2, 2};
    EXPECT_FALSE(srs::spearmanRho(x, c).has_value());
    EXPECT_FALSE(srs::kendallTauB(x, c).tau.has_value());
    EXPECT_FALSE(srs::spearmanRho(std::vector<double>{1}, std::vector<double>{3}).has_value());
    EXPECT_FALSE(srs::kendallTauB(std::vector<double>{}, std::vector<double>{}).tau.has_value());
}

TEST(RankCorrelation, BadInputThrows) {
    const std::vector<double> x = {1, 2, 3};
    const std::vector<double> shorter = {1, 2};
    const std::vector<double> withNaN = {1, std::nan(""), 3};
    EXPECT_THROW((void)srs::spearmanRho(x, shorter), srs::Error);
    EXPECT_THROW((void)srs::kendallTauB(x, shorter), srs::Error);
    EXPECT_THROW((void)srs::kendallTauB(x, withNaN), srs::Error);
}

TEST(RankCorrelation, AverageRanksOfTies) {
    const std::vector<double> v = {10, 20, 20, 5, 20};
    const std::vector<double> expected = {2, 4, 4, 1, 4};  // ranks 3,4,5 share 4
    EXPECT_EQ(srs::averageRanks(v), expected);
}

// 1,000 random inputs with and without ties, against the O(n²) references.
TEST(RankCorrelation, MatchesBruteForceOnRandomInputs) {
    std::mt19937_64 rng(20261214);
    for (int trial = 0; trial < 1000; ++trial) {
        const bool ties = trial % 2 == 1;
        const std::size_t n = 2 + rng() % 150;
        std::vector<double> x(n), y(n);
        std::uniform_real_distribution<double> real(-1000.0, 1000.0);
        std::uniform_int_distribution<int> small(0, 6);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = ties ? small(rng) : real(rng);
            y[i] = ties ? small(rng) : real(rng);
            if (trial % 7 == 0)
                y[i] = x[i] + (ties ? small(rng) : real(rng) * 0.1);  // correlated
        }
        const auto b = bruteKendall(x, y);
        const auto k = srs::kendallTauB(x, y);
        ASSERT_EQ(k.discordant, b.discordant) << "trial " << trial;
        ASSERT_EQ(k.concordant, b.concordant) << "trial " << trial;
        ASSERT_EQ(k.tiedX, b.tiedX);
        ASSERT_EQ(k.tiedY, b.tiedY);
        ASSERT_EQ(k.tau.has_value(), b.defined);
        if (b.defined) {
            ASSERT_NEAR(*k.tau, b.tauB, 1e-12) << "trial " << trial;
        }
        const auto s = srs::spearmanRho(x, y);
        const auto bs = bruteSpearman(x, y);
        ASSERT_EQ(s.has_value(), bs.has_value());
        if (bs) {
            ASSERT_NEAR(*s, *bs, 1e-12) << "trial " << trial;
        }
        if (!ties && b.defined) {
            // without ties τ-b is the thesis's τ = 2(P-Q)/(n(n-1)) (eq 3.2)
            const double tauA = 2.0 * static_cast<double>(b.concordant - b.discordant) /
                                (static_cast<double>(n) * static_cast<double>(n - 1));
            ASSERT_NEAR(*k.tau, tauA, 1e-12);
        }
    }
}
