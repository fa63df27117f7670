// The scene decision against the four worked examples of thesis Appendix C,
// plus hand-computed cases for the rules the thesis leaves open.
#include <gtest/gtest.h>

#include <cmath>

#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"

namespace {

srs::MatchStatisticRow row(const char* id, double n, double rx, double ry, double rz, double tx,
                           double ty, double tz) {
    srs::MatchStatisticRow r;
    r.referenceId = id;
    r.place = id;
    r.nPercent = n;
    r.rho = {rx, ry, rz};
    r.tau = {tx, ty, tz};
    return r;
}

// Half a unit of the last printed digit: the thesis prints two decimals.
constexpr double kPrinted2 = 0.005;

const srs::DecisionParameters kDefaults{};

}  // namespace

TEST(SceneDecision, AppendixC1PositiveAcceptedAtEquality) {
    const auto t =
        srs::decideScene({row("Nat2_4", 45.0, 1.0, 1.0, 0.68, 0.98, 0.98, 0.67)}, kDefaults);
    ASSERT_TRUE(t.candidate.has_value());
    EXPECT_EQ(t.delta.size(), 1u);
    EXPECT_FALSE(t.ambiguous);
    // Ξ_s = the row itself
    EXPECT_DOUBLE_EQ(t.xi.nPercent, 45.0);
    EXPECT_DOUBLE_EQ(t.xi.rho[0], 1.0);
    EXPECT_DOUBLE_EQ(t.xi.rho[2], 0.68);
    EXPECT_DOUBLE_EQ(t.xi.tau[2], 0.67);
    EXPECT_NEAR(t.dT, 0.40, kPrinted2);
    // D_t = G_cand exactly, so the equality of eq 6.10 decides: ACCEPT
    EXPECT_EQ(t.dT, t.gCand);
    EXPECT_TRUE(t.accepted());
    ASSERT_NE(t.match(), nullptr);
    EXPECT_EQ(t.match()->referenceId, "Nat2_4");
}

TEST(SceneDecision, AppendixC2NegativeRejectedWithPrintedThresholdVector) {
    const auto t = srs::decideScene({row("cand", 12.0, 0.57, 0.31, 0.11, 0.39, 0.25, 0.10),
                                     row("other", 11.0, -0.18, 0.19, 0.60, -0.19, 0.10, 0.58)},
                                    kDefaults);
    ASSERT_EQ(t.delta.size(), 2u);
    EXPECT_EQ(*t.candidate, 0u);
    EXPECT_TRUE(t.candidateInDelta);
    // Ξ_s = [12.0 0.57 0.31 0.60 0.39 0.25 0.58] (App. C.2)
    const double expected[7] = {12.0, 0.57, 0.31, 0.60, 0.39, 0.25, 0.58};
    const double got[7] = {t.xi.nPercent, t.xi.rho[0], t.xi.rho[1], t.xi.rho[2],
                           t.xi.tau[0],   t.xi.tau[1], t.xi.tau[2]};
    for (int i = 0; i < 7; ++i)
        EXPECT_NEAR(got[i], expected[i], 1e-12) << "entry " << i;
    EXPECT_NEAR(t.dT, 0.054, 0.0005);
    EXPECT_FALSE(t.accepted());
    EXPECT_EQ(t.match(), nullptr);
    // medians of the composite matrices by hand: Σ sorted -0.18 .11 .19 .31 .57 .60 -> 0.25;
    // Λ sorted -0.19 .10 .10 .25 .39 .58 -> 0.175
    EXPECT_NEAR(t.medianRho, 0.25, 1e-12);
    EXPECT_NEAR(t.medianTau, 0.175, 1e-12);
    EXPECT_NEAR(t.tRank(), 0.175, 1e-12);
}

TEST(SceneDecision, AppendixC2ProseRuleDoesNotReproduceThePrintedXi) {
    srs::DecisionParameters prose;
    prose.tRankRule = srs::TRankRule::MinOfFamilies;
    const auto t = srs::decideScene({row("cand", 12.0, 0.57, 0.31, 0.11, 0.39, 0.25, 0.10),
                                     row("other", 11.0, -0.18, 0.19, 0.60, -0.19, 0.10, 0.58)},
                                    prose);
    // one t_rank = 0.175 lets 0.19 into Sρy: median(0.31, 0.19) = 0.25, not the printed 0.31
    EXPECT_NEAR(t.xi.rho[1], 0.25, 1e-12);
    EXPECT_FALSE(t.accepted());
}

TEST(SceneDecision, AppendixC31AmbiguousRejectedByRaisedMinimum) {
    const auto t =
        srs::decideScene({row("ref2", 3.8, 0.37, 0.70, 0.44, 0.28, 0.61, 0.41)}, kDefaults);
    EXPECT_TRUE(t.delta.empty());
    EXPECT_TRUE(t.ambiguous);
    EXPECT_EQ(t.dT, t.gCand);
    EXPECT_NEAR(t.gCand, 0.018, kPrinted2 / 5);
    EXPECT_DOUBLE_EQ(t.dMinUsed, 0.05);
    EXPECT_FALSE(t.accepted());
}

TEST(SceneDecision, AppendixC32AmbiguousAcceptedWithSbwrMinimum) {
    srs::DecisionParameters sbwr;
    sbwr.dMinAmbiguous = 0.03;  // C.3.2 uses D*_min = 0.03 for SBWR
    const auto t = srs::decideScene({row("ref19", 7.0, 0.61, 0.68, 0.45, 0.41, 0.54, 0.39)}, sbwr);
    EXPECT_TRUE(t.ambiguous);
    EXPECT_NEAR(t.gCand, 0.036, 0.0005);
    EXPECT_DOUBLE_EQ(t.dMinUsed, 0.03);
    EXPECT_TRUE(t.accepted());
    // with the default D*_min = 0.05 the same scene is rejected
    EXPECT_FALSE(
        srs::decideScene({row("ref19", 7.0, 0.61, 0.68, 0.45, 0.41, 0.54, 0.39)}, kDefaults)
            .accepted());
}

TEST(SceneDecision, EmptyDatabaseRejectsWithoutCandidate) {
    const auto t = srs::decideScene({}, kDefaults);
    EXPECT_FALSE(t.candidate.has_value());
    EXPECT_FALSE(t.accepted());
    EXPECT_NE(t.explanation().find("empty"), std::string::npos);
}

TEST(SceneDecision, CandidateOutsideDeltaUsesLargestPercentOfDelta) {
    // The best G_c has N% = 9 (< t_% = 10): not in Δ_s. Δ_s = rows b, c.
    // G_c by eq 6.3: a = 9/200·2·0.9 = 0.081; b = 20/200·(0.2+0.2) = 0.04; c =
    // 15/200·(0.3+0.3)=0.045
    const auto t = srs::decideScene(
        {row("a", 9.0, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9), row("b", 20.0, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2),
         row("c", 15.0, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3)},
        kDefaults);
    EXPECT_EQ(*t.candidate, 0u);
    EXPECT_FALSE(t.candidateInDelta);
    ASSERT_EQ(t.delta.size(), 2u);
    EXPECT_EQ(t.delta[0], 2u);  // by decreasing G_c: c then b
    EXPECT_EQ(t.delta[1], 1u);
    EXPECT_DOUBLE_EQ(t.xi.nPercent, 20.0);  // eq 6.14: max N% of Δ_s
    // medians 0.25 each; entries > 0.25: only c's 0.3 -> Ξ = 0.3 everywhere
    EXPECT_NEAR(t.xi.rho[0], 0.3, 1e-12);
    EXPECT_NEAR(t.dT, 20.0 / 200.0 * 0.6, 1e-12);
    EXPECT_TRUE(t.accepted());  // 0.081 >= 0.06 and >= 0.01
}

TEST(SceneDecision, NTopLimitsDelta) {
    std::vector<srs::MatchStatisticRow> pi;
    for (int i = 0; i < 8; ++i)
        pi.push_back(
            row(("r" + std::to_string(i)).c_str(), 20.0 + i, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5));
    const auto t = srs::decideScene(pi, kDefaults);
    EXPECT_EQ(t.topGc.size(), 5u);
    EXPECT_EQ(t.delta.size(), 5u);
    EXPECT_EQ(t.delta.front(), 7u);  // the largest G_c is the largest N%
    EXPECT_EQ(t.percentPassed.size(), 8u);
}

TEST(SceneDecision, TiedGcKeepsTheFirstRow) {
    const auto t = srs::decideScene(
        {row("first", 20, .5, .5, .5, .5, .5, .5), row("second", 20, .5, .5, .5, .5, .5, .5)},
        kDefaults);
    EXPECT_EQ(*t.candidate, 0u);
}

TEST(SceneDecision, ColumnWithNothingAboveThresholdFallsBackToItsMedian) {
    // Spearman family {0.9,0.9,0.1, 0.9,0.9,0.1}: median 0.9 > cap -> t = 0.6; z column
    // {0.1, 0.1} has no entry > 0.6 -> fallback median 0.1.
    const auto t = srs::decideScene(
        {row("a", 30, 0.9, 0.9, 0.1, 0.9, 0.9, 0.1), row("b", 25, 0.9, 0.9, 0.1, 0.9, 0.9, 0.1)},
        kDefaults);
    EXPECT_DOUBLE_EQ(t.tRankRho, 0.6);
    EXPECT_TRUE(t.rhoEntries[2].fallback);
    EXPECT_NEAR(t.xi.rho[2], 0.1, 1e-12);
    EXPECT_FALSE(t.rhoEntries[0].fallback);
}

TEST(SceneDecision, SimpleVariantUsesPercentOnly) {
    const auto pi = std::vector<srs::MatchStatisticRow>{
        row("manyMatches", 12.0, -0.5, -0.5, -0.5, -0.5, -0.5, -0.5),
        row("ordered", 8.0, 1, 1, 1, 1, 1, 1)};
    const auto simp10 = srs::decideScene(pi, kDefaults, srs::variantFromName("simp10"));
    EXPECT_EQ(*simp10.candidate, 0u);  // most matches, rank correlations ignored
    EXPECT_TRUE(simp10.accepted());    // 12 > 10
    const auto pi2 = std::vector<srs::MatchStatisticRow>{row("a", 10.0, 1, 1, 1, 1, 1, 1)};
    EXPECT_FALSE(
        srs::decideScene(pi2, kDefaults, srs::variantFromName("simp10")).accepted());  // not > 10
    EXPECT_TRUE(srs::decideScene(pi2, kDefaults, srs::variantFromName("simp5")).accepted());
}

TEST(SceneDecision, SpatialMasksChangeTheMeans) {
    // C.2 with z disabled: G_c = 12/200·((0.57+0.31)/2 + (0.39+0.25)/2) = 0.0456
    const auto pi = std::vector<srs::MatchStatisticRow>{
        row("cand", 12.0, 0.57, 0.31, 0.11, 0.39, 0.25, 0.10),
        row("other", 11.0, -0.18, 0.19, 0.60, -0.19, 0.10, 0.58)};
    const auto t = srs::decideScene(pi, kDefaults, srs::variantFromName("dis_z"));
    EXPECT_NEAR(t.pi[0].gc, 12.0 / 200.0 * (0.44 + 0.32), 1e-12);
    EXPECT_TRUE(std::isnan(t.xi.rho[2]));
    EXPECT_FALSE(t.rhoEntries[2].active);
    // en_x: only x: G_c = 12/200·(0.57 + 0.39) = 0.0576
    const auto e = srs::decideScene(pi, kDefaults, srs::variantFromName("en_x"));
    EXPECT_NEAR(e.pi[0].gc, 12.0 / 200.0 * 0.96, 1e-12);
}

TEST(SceneDecision, SingleFrameSceneLeavesZOut) {
    auto r = row("single", 30.0, 0.8, 0.6, 0.0, 0.7, 0.5, 0.0);
    r.available = {true, true, false};
    const auto t = srs::decideScene({r}, kDefaults);
    EXPECT_NEAR(t.gCand, 30.0 / 200.0 * (0.7 + 0.6), 1e-12);
    EXPECT_TRUE(std::isnan(t.xi.rho[2]));
    EXPECT_NE(t.explanation().find("single-frame"), std::string::npos);
}

TEST(SceneDecision, RejectsBadRowsAndTheBowRule) {
    EXPECT_THROW((void)srs::decideScene({row("x", 120.0, 0, 0, 0, 0, 0, 0)}, kDefaults),
                 srs::Error);
    EXPECT_THROW((void)srs::decideScene({row("x", 10.0, 1.5, 0, 0, 0, 0, 0)}, kDefaults),
                 srs::Error);
    EXPECT_THROW((void)srs::decideScene({row("x", 10.0, std::nan(""), 0, 0, 0, 0, 0)}, kDefaults),
                 srs::Error);
    EXPECT_THROW((void)srs::decideScene({row("x", 10, 0, 0, 0, 0, 0, 0)}, kDefaults,
                                        srs::variantFromName("bow")),
                 srs::Error);
}

TEST(SceneDecision, ExplanationNamesTheReasons) {
    const auto t = srs::decideScene({row("cand", 12.0, 0.57, 0.31, 0.11, 0.39, 0.25, 0.10),
                                     row("other", 11.0, -0.18, 0.19, 0.60, -0.19, 0.10, 0.58)},
                                    kDefaults);
    const auto text = t.explanation();
    EXPECT_NE(text.find("REJECT"), std::string::npos);
    EXPECT_NE(text.find("D_t = 0.054"), std::string::npos);
    EXPECT_NE(text.find("from row 2 (other)"), std::string::npos);  // Sρz came from the 2nd row
}
