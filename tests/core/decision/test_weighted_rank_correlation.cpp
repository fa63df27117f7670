// The weighted rank correlations of G_cw (thesis eq 8.1, weighted_rank_correlation.hpp):
// hand computations with and without ties, equal weights giving back eq 3.1 / 3.2 (the
// unweighted functions, written independently), a zero weight removing its row, the
// undefined cases and bad input; G_cw by hand and equal to G_c with equal weights.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "srs/decision/global_configuration_coefficient.hpp"
#include "srs/decision/rank_correlation.hpp"
#include "srs/decision/weighted_rank_correlation.hpp"
#include "srs/error.hpp"

namespace {

const std::vector<double> kX{1, 2, 3};
const std::vector<double> kY{1, 3, 2};
const std::vector<double> kW{2, 1, 1};

}  // namespace

// ranks r = (1,2,3), s = (1,3,2); weights (2,1,1): r̄ = s̄ = 7/4;
// Σw·dr·ds = 2·9/16 + 5/16 + 5/16 = 28/16, Σw·dr² = Σw·ds² = 44/16: ρ_w = 7/11
// (unweighted: 1 − 6·2/24 = 0.5).
TEST(WeightedRankCorrelation, SpearmanByHand) {
    EXPECT_NEAR(*srs::weightedSpearmanRho(kX, kY, kW), 7.0 / 11.0, 1e-12);
    EXPECT_NEAR(*srs::spearmanRho(kX, kY), 0.5, 1e-12);
}

// pairs (1,2) and (1,3) concordant, weight 2 each; (2,3) discordant, weight 1:
// τ_w = (4 − 1)/5 = 0.6 (unweighted: 1/3).
TEST(WeightedRankCorrelation, KendallByHand) {
    EXPECT_NEAR(*srs::weightedKendallTau(kX, kY, kW), 0.6, 1e-12);
}

// x = (1,1,2), y = (1,2,3), w = (1,2,3): pair (1,2) tied in x (weight 2), (1,3) and
// (2,3) concordant (3 and 6); T = 11, X_w = 2, Y_w = 0: τ_w = 9/√(9·11).
TEST(WeightedRankCorrelation, KendallWithTiesByHand) {
    const std::vector<double> x{1, 1, 2}, y{1, 2, 3}, w{1, 2, 3};
    EXPECT_NEAR(*srs::weightedKendallTau(x, y, w), 9.0 / std::sqrt(99.0), 1e-12);
}

TEST(WeightedRankCorrelation, EqualWeightsGiveTheThesissCorrelations) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> value(0, 9);  // ties on purpose
    for (int trial = 0; trial < 50; ++trial) {
        const std::size_t n = 3 + static_cast<std::size_t>(trial);
        std::vector<double> x(n), y(n);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = value(rng);
            y[i] = value(rng);
        }
        const std::vector<double> ones(n, 1.0), threes(n, 3.0);
        const auto rho = srs::spearmanRho(x, y);
        const auto tau = srs::kendallTauB(x, y).tau;
        ASSERT_EQ(rho.has_value(), srs::weightedSpearmanRho(x, y, ones).has_value());
        ASSERT_EQ(tau.has_value(), srs::weightedKendallTau(x, y, threes).has_value());
        if (rho) {
            EXPECT_NEAR(*srs::weightedSpearmanRho(x, y, ones), *rho, 1e-12);
            EXPECT_NEAR(*srs::weightedSpearmanRho(x, y, threes), *rho, 1e-12);
        }
        if (tau) {
            EXPECT_NEAR(*srs::weightedKendallTau(x, y, threes), *tau, 1e-12);
        }
    }
}

// τ_w with a zero weight is τ of the other rows. (ρ_w is not: the ranks are of every
// row, the weight only leaves the row out of the sums.)
TEST(WeightedRankCorrelation, AZeroWeightLeavesItsRowOut) {
    const std::vector<double> x{1, 2, 3, 4}, y{2, 1, 4, 3}, w{1, 1, 0, 1};
    const std::vector<double> x3{1, 2, 4}, y3{2, 1, 3};
    EXPECT_NEAR(*srs::weightedKendallTau(x, y, w), *srs::kendallTauB(x3, y3).tau, 1e-12);
}

TEST(WeightedRankCorrelation, UndefinedCases) {
    const std::vector<double> x{1, 1, 5}, y{1, 2, 3};
    EXPECT_FALSE(srs::weightedSpearmanRho(x, y, std::vector<double>{1, 1, 0}));  // x constant
    EXPECT_FALSE(srs::weightedKendallTau(x, y, std::vector<double>{1, 1, 0}));
    EXPECT_FALSE(srs::weightedSpearmanRho(y, y, std::vector<double>{0, 0, 4}));  // one row
    EXPECT_FALSE(srs::weightedKendallTau(y, y, std::vector<double>{0, 0, 4}));
    EXPECT_TRUE(srs::weightedSpearmanRho(x, y, std::vector<double>{1, 0, 1e-9}));
}

TEST(WeightedRankCorrelation, BadInputThrows) {
    const std::vector<double> x{1, 2, 3}, y{1, 2, 3};
    EXPECT_THROW((void)srs::weightedSpearmanRho(x, y, std::vector<double>{1, -1, 1}), srs::Error);
    EXPECT_THROW((void)srs::weightedKendallTau(x, y, std::vector<double>{1, NAN, 1}), srs::Error);
    EXPECT_THROW((void)srs::weightedKendallTau(x, y, std::vector<double>{1, 1}), srs::Error);
    EXPECT_THROW((void)srs::weightedSpearmanRho(std::vector<double>{1, NAN, 3}, y, kW), srs::Error);
}

// Three matches of weights 2, 1, 1 of a test weighing 8 (N%_w = 50), x and y both as kX
// / kY, a single-frame scene (no z): G_cw = 50/200 · (7/11 + 0.6).
TEST(WeightedConfigurationCoefficient, ByHand) {
    srs::MatchingMatrix m;
    for (std::size_t i = 0; i < 3; ++i)
        m.rows.push_back({kX[i], kX[i], NAN, kY[i], kY[i], NAN, srs::Channel::V});
    const auto row = srs::weightedGlobalConfigurationCoefficient(
        m, kW, 8.0, 10, {true, true, false}, srs::DecisionParameters{}, "r");
    EXPECT_NEAR(row.nPercent, 50.0, 1e-12);
    EXPECT_NEAR(row.rho[0], 7.0 / 11.0, 1e-12);
    EXPECT_NEAR(row.tau[1], 0.6, 1e-12);
    EXPECT_FALSE(row.rhoDefined[2]);
    EXPECT_NEAR(row.gc, 0.25 * (7.0 / 11.0 + 0.6), 1e-12);
    EXPECT_THROW((void)srs::weightedGlobalConfigurationCoefficient(
                     m, kW, 3.0, 10, {true, true, false}, srs::DecisionParameters{}),
                 srs::Error);  // the matches weigh 4, more than the test's 3
}

TEST(WeightedConfigurationCoefficient, EqualWeightsGiveGc) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 100);
    srs::MatchingMatrix m;
    for (int i = 0; i < 40; ++i)
        m.rows.push_back({u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), srs::Channel::H});
    const std::vector<double> ones(m.rows.size(), 1.0);
    const srs::DecisionParameters p;
    const auto gc = srs::globalConfigurationCoefficient(m, 120, {true, true, true}, p);
    const auto gcw =
        srs::weightedGlobalConfigurationCoefficient(m, ones, 120.0, 120, {true, true, true}, p);
    EXPECT_NEAR(gcw.nPercent, gc.nPercent, 1e-12);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(gcw.rho[i], gc.rho[i], 1e-12);
        EXPECT_NEAR(gcw.tau[i], gc.tau[i], 1e-12);
    }
    EXPECT_NEAR(gcw.gc, gc.gc, 1e-12);
}
