// G_c (eq 6.3-6.7) on hand-computed Matching matrices.
#include <gtest/gtest.h>

#include <limits>

#include "srs/decision/global_configuration_coefficient.hpp"
#include "srs/error.hpp"

namespace {

srs::MatchingMatrix matrix(std::initializer_list<std::array<double, 6>> rows) {
    srs::MatchingMatrix m;
    for (const auto& r : rows)
        m.rows.push_back({r[0], r[1], r[2], r[3], r[4], r[5]});
    return m;
}

const srs::DecisionParameters kDefaults{};
const srs::DimensionMask kAll{true, true, true};

}  // namespace

TEST(GlobalConfigurationCoefficient, PerfectlyPreservedConfiguration) {
    // 4 of 10 test keypoints matched, order kept in x, y and d: ρ = τ = 1, G_c = 40/200·2 = 0.4
    const auto m = matrix({{1, 10, 0.1, 101, 50, 0.2},
                           {2, 20, 0.2, 102, 60, 0.3},
                           {3, 30, 0.3, 103, 70, 0.5},
                           {4, 40, 0.4, 104, 80, 0.9}});
    const auto r = srs::globalConfigurationCoefficient(m, 10, kAll, kDefaults, "ref");
    EXPECT_DOUBLE_EQ(r.nPercent, 40.0);
    for (int i = 0; i < 3; ++i) {
        EXPECT_DOUBLE_EQ(r.rho[i], 1.0);
        EXPECT_DOUBLE_EQ(r.tau[i], 1.0);
    }
    EXPECT_DOUBLE_EQ(r.gc, 0.4);
    EXPECT_EQ(r.matches, 4u);
}

TEST(GlobalConfigurationCoefficient, ReversedXIsNotClipped) {
    // x reversed: ρx = τx = -1; means (−1+1+1)/3 = 1/3: G_c = 40/200·(2/3) = 0.1333
    const auto m = matrix({{1, 10, 0.1, 104, 50, 0.2},
                           {2, 20, 0.2, 103, 60, 0.3},
                           {3, 30, 0.3, 102, 70, 0.5},
                           {4, 40, 0.4, 101, 80, 0.9}});
    const auto r = srs::globalConfigurationCoefficient(m, 10, kAll, kDefaults);
    EXPECT_DOUBLE_EQ(r.rho[0], -1.0);
    EXPECT_NEAR(r.gc, 0.4 / 3.0, 1e-12);
}

TEST(GlobalConfigurationCoefficient, FewerThanThreeMatchesCarryNoRankInformation) {
    const auto m = matrix({{1, 1, 1, 1, 1, 1}, {2, 2, 2, 2, 2, 2}});
    const auto r = srs::globalConfigurationCoefficient(m, 10, kAll, kDefaults);
    EXPECT_DOUBLE_EQ(r.nPercent, 20.0);
    EXPECT_FALSE(r.rhoDefined[0]);
    EXPECT_DOUBLE_EQ(r.gc, 0.0);
}

TEST(GlobalConfigurationCoefficient, ConstantDepthColumnCountsZero) {
    // all d2 equal (one depth cluster): z undefined -> 0; x, y perfect:
    // G_c = 30/200·(2/3 + 2/3) = 0.2
    const auto m = matrix({{1, 1, 0.1, 1, 1, 0.5}, {2, 2, 0.2, 2, 2, 0.5}, {3, 3, 0.3, 3, 3, 0.5}});
    const auto r = srs::globalConfigurationCoefficient(m, 10, kAll, kDefaults);
    EXPECT_FALSE(r.rhoDefined[2]);
    EXPECT_FALSE(r.tauDefined[2]);
    EXPECT_TRUE(r.rhoDefined[0]);
    EXPECT_NEAR(r.gc, 0.2, 1e-12);
}

TEST(GlobalConfigurationCoefficient, UnavailableDepthIsLeftOutOfTheMeans) {
    // single-frame scene: x, y perfect, z unavailable: G_c = 30/200·(1 + 1) = 0.3
    const auto m = matrix({{1, 1, 0, 1, 1, 0}, {2, 2, 0, 2, 2, 0}, {3, 3, 0, 3, 3, 0}});
    const auto r = srs::globalConfigurationCoefficient(m, 10, {true, true, false}, kDefaults);
    EXPECT_NEAR(r.gc, 0.3, 1e-12);
    EXPECT_FALSE(r.available[2]);
}

TEST(GlobalConfigurationCoefficient, NoTestKeypointsAndNoMatches) {
    const auto r = srs::globalConfigurationCoefficient({}, 0, kAll, kDefaults);
    EXPECT_DOUBLE_EQ(r.nPercent, 0.0);
    EXPECT_DOUBLE_EQ(r.gc, 0.0);
    EXPECT_THROW(
        (void)srs::globalConfigurationCoefficient(matrix({{1, 1, 1, 1, 1, 1}}), 0, kAll, kDefaults),
        srs::Error);
}

TEST(GlobalConfigurationCoefficient, UnknownDepthsAreLeftOutOfTheDepthCorrelationOnly) {
    // 5 of 10 test keypoints matched; x and y in order over all 5. Rows 2 and 4
    // have an unknown depth (NaN, depth.keep_unreliable_without_depth) on one
    // side; over the other three rows d is reversed: ρz = τz = −1 by hand
    // (d1 0.1 0.3 0.5 against d2 0.9 0.5 0.2). The NaN rows' "depths" would
    // otherwise be anything. G_c = 50/200·((1+1−1)/3 + (1+1−1)/3) = 1/6.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto m = matrix({{1, 10, 0.1, 101, 50, 0.9},
                           {2, 20, nan, 102, 60, 0.8},
                           {3, 30, 0.3, 103, 70, 0.5},
                           {4, 40, 0.4, 104, 80, nan},
                           {5, 50, 0.5, 105, 90, 0.2}});
    const auto r = srs::globalConfigurationCoefficient(m, 10, kAll, kDefaults);
    EXPECT_DOUBLE_EQ(r.nPercent, 50.0);
    EXPECT_EQ(r.matches, 5u);
    EXPECT_DOUBLE_EQ(r.rho[0], 1.0);
    EXPECT_DOUBLE_EQ(r.tau[1], 1.0);
    ASSERT_TRUE(r.rhoDefined[2]);
    EXPECT_DOUBLE_EQ(r.rho[2], -1.0);
    EXPECT_DOUBLE_EQ(r.tau[2], -1.0);
    EXPECT_NEAR(r.gc, 1.0 / 6.0, 1e-12);
    // with only two rows of known depth z carries no rank information: 0,
    // while x and y still count: G_c = 50/200·(2/3 + 2/3) = 1/3
    const auto few = matrix({{1, 10, 0.1, 101, 50, 0.9},
                             {2, 20, nan, 102, 60, 0.8},
                             {3, 30, nan, 103, 70, 0.5},
                             {4, 40, 0.4, 104, 80, nan},
                             {5, 50, 0.5, 105, 90, 0.2}});
    const auto g = srs::globalConfigurationCoefficient(few, 10, kAll, kDefaults);
    EXPECT_FALSE(g.rhoDefined[2]);
    EXPECT_TRUE(g.rhoDefined[0]);
    EXPECT_NEAR(g.gc, 1.0 / 3.0, 1e-12);
}
