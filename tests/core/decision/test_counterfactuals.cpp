// Issue 16: the counterfactuals of a decision. Each one is checked by
// re-deciding at its flip value (it flips) and by a brute-force scan of the
// values between the current one and it (none flips): on the four tables of
// Appendix C and on random Π_s tables.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "srs/decision/counterfactuals.hpp"
#include "srs/decision/match_statistics_csv.hpp"
#include "srs/decision/scene_decision.hpp"

namespace {

std::string outcome(const srs::DecisionTrace& t) {
    return std::string(srs::toString(t.decision)) + (t.match() ? t.match()->referenceId : "");
}

/// Every counterfactual flips at flip_at, and no value strictly between the
/// current one and flip_at flips (scanned on a fine grid, and at the doubles next to flip_at).
void checkCounterfactuals(const srs::DecisionTrace& t, int* flips = nullptr) {
    const std::string now = outcome(t);
    for (const auto& c : srs::decisionCounterfactuals(t)) {
        if (!c.flipAt) {
            // none in range: a scan of the range finds none either
            const bool integer = c.parameter == "decision.n_top";
            const double lo = c.parameter == "decision.t_percent"    ? 0.0
                              : c.parameter == "decision.t_rank_cap" ? -1.0
                              : integer                              ? 1.0
                                                                     : 0.0;
            const double hi = c.parameter == "decision.t_percent" ? 100.0
                              : integer ? static_cast<double>(t.pi.size()) + 2
                                        : 1.0;
            for (int k = 0; k <= 2000; ++k) {
                double v = lo + (hi - lo) * k / 2000.0;
                if (integer)
                    v = std::round(v);
                const auto again = srs::decideScene(
                    t.pi, srs::withParameter(t.parameters, c.parameter, v), t.variant);
                ASSERT_EQ(outcome(again), now) << c.parameter << " = " << v << " flips after all";
            }
            continue;
        }
        if (flips)
            ++*flips;
        const double f = *c.flipAt;
        const auto at =
            srs::decideScene(t.pi, srs::withParameter(t.parameters, c.parameter, f), t.variant);
        EXPECT_NE(outcome(at), now) << c.parameter << " at " << f;
        EXPECT_EQ(at.decision, c.decisionAfter);
        const bool integer = c.parameter == "decision.n_top";
        const double before =
            integer ? f + (f > c.current ? -1.0 : 1.0) : std::nextafter(f, c.current);
        if ((before - c.current) * (f - c.current) > 0 || before == c.current) {
            const auto b = srs::decideScene(
                t.pi, srs::withParameter(t.parameters, c.parameter, before), t.variant);
            EXPECT_EQ(outcome(b), now) << c.parameter << " just before " << f;
        }
        for (int k = 1; k < 400; ++k) {
            double v = c.current + (f - c.current) * k / 400.0;
            if (integer)
                v = std::trunc(v);
            if (v == f)
                continue;
            const auto b =
                srs::decideScene(t.pi, srs::withParameter(t.parameters, c.parameter, v), t.variant);
            ASSERT_EQ(outcome(b), now) << c.parameter << " flips at " << v << ", nearer than " << f;
        }
    }
}

TEST(Counterfactuals, AppendixCTables) {
    const std::filesystem::path dir = SRS_SOURCE_DIR "/resources/demo";
    for (const char* name :
         {"appendix_c1.csv", "appendix_c2.csv", "appendix_c31.csv", "appendix_c32.csv"}) {
        const auto table = srs::readMatchStatisticsCsv(dir / name);
        srs::DecisionParameters p;
        if (std::string(name) == "appendix_c32.csv")
            p.dMinAmbiguous = 0.03;
        const auto t = srs::decideScene(table.rows, p, srs::Variant{});
        SCOPED_TRACE(name);
        checkCounterfactuals(t);
        // C.1 accepts with G_cand = D_t = 0.092 (Δ_s holds only the candidate): raising
        // D_min just above G_cand rejects it
        if (std::string(name) == "appendix_c1.csv") {
            ASSERT_TRUE(t.accepted());
            for (const auto& c : srs::decisionCounterfactuals(t))
                if (c.parameter == "decision.d_min") {
                    ASSERT_TRUE(c.flipAt.has_value());
                    EXPECT_EQ(*c.flipAt, std::nextafter(t.gCand, 2.0));
                    EXPECT_EQ(c.decisionAfter, srs::SceneDecision::Reject);
                }
        }
    }
}

TEST(Counterfactuals, RandomTablesAgainstABruteForceScan) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int flips = 0;
    for (int trial = 0; trial < 60; ++trial) {
        std::vector<srs::MatchStatisticRow> pi;
        const int n = 2 + trial % 7;
        for (int i = 0; i < n; ++i) {
            srs::MatchStatisticRow r;
            r.referenceId = "r" + std::to_string(i);
            r.place = r.referenceId;
            r.nPercent = 30.0 * u(rng) * u(rng);
            for (int d = 0; d < 3; ++d) {
                r.rho[static_cast<std::size_t>(d)] = 2.0 * u(rng) - 0.6;
                r.tau[static_cast<std::size_t>(d)] =
                    std::clamp(r.rho[static_cast<std::size_t>(d)] - 0.1, -1.0, 1.0);
                r.rho[static_cast<std::size_t>(d)] =
                    std::clamp(r.rho[static_cast<std::size_t>(d)], -1.0, 1.0);
            }
            r.available = {true, true, trial % 3 != 0};
            pi.push_back(r);
        }
        srs::DecisionParameters p;
        p.nTop = 1 + trial % 5;
        const auto t = srs::decideScene(pi, p, srs::Variant{});
        SCOPED_TRACE("trial " + std::to_string(trial));
        checkCounterfactuals(t, &flips);
    }
    EXPECT_GT(flips, 100) << "too few flips: the test checks little";
}

}  // namespace
