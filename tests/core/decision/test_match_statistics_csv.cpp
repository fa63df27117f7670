// Reading Π_s tables: the Appendix C rows, and errors that name line and column.
#include <gtest/gtest.h>

#include "srs/decision/match_statistics_csv.hpp"
#include "srs/error.hpp"

namespace {

std::string errorOf(const std::string& text) {
    try {
        (void)srs::parseMatchStatisticsCsv(text, "pi.csv");
    } catch (const srs::Error& e) {
        return e.what();
    }
    return {};
}

const char* kHeader = "id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z,Gc\n";

}  // namespace

TEST(MatchStatisticsCsv, AppendixCRowsAgreeWithEquation63WithinPrintedPrecision) {
    // every printed G_c of App. C agrees with eq 6.3 recomputed from its rounded row
    const auto t =
        srs::parseMatchStatisticsCsv(std::string(kHeader) +
                                         "c1,45.0,1.0,1.0,0.68,0.98,0.98,0.67,0.40\n"
                                         "c2a,12.0,0.57,0.31,0.11,0.39,0.25,0.10,0.035\n"
                                         "c2b,11.0,-0.18,0.19,0.60,-0.19,0.10,0.58,0.021\n"
                                         "c31,3.8,0.37,0.70,0.44,0.28,0.61,0.41,0.018\n"
                                         "c32,7.0,0.61,0.68,0.45,0.41,0.54,0.39,0.036\n",
                                     "appendix-c.csv");
    ASSERT_EQ(t.rows.size(), 5u);
    EXPECT_NEAR(t.rows[0].gc, 0.40, 0.005);
    EXPECT_NEAR(t.rows[1].gc, 0.035, 0.001);
    EXPECT_NEAR(t.rows[2].gc, 0.021, 0.001);
    EXPECT_NEAR(t.rows[3].gc, 0.018, 0.001);
    EXPECT_NEAR(t.rows[4].gc, 0.036, 0.001);
    ASSERT_TRUE(t.givenGc[0].has_value());
    EXPECT_DOUBLE_EQ(*t.givenGc[0], 0.40);
}

TEST(MatchStatisticsCsv, GcIsOptional) {
    const auto t = srs::parseMatchStatisticsCsv(
        "id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z\nr,40,1,1,1,1,1,1\n", "pi.csv");
    EXPECT_DOUBLE_EQ(t.rows[0].gc, 0.4);
    EXPECT_FALSE(t.givenGc[0].has_value());
}

TEST(MatchStatisticsCsv, EmptyDepthCellsMeanNoDepth) {
    const auto t = srs::parseMatchStatisticsCsv(
        std::string(kHeader) + "r,30,0.8,0.6,,0.7,0.5,,0.195\n", "pi.csv");
    EXPECT_FALSE(t.rows[0].available[2]);
    EXPECT_NEAR(t.rows[0].gc, 0.195, 1e-12);
}

TEST(MatchStatisticsCsv, ErrorsNameLineAndColumn) {
    EXPECT_NE(errorOf("").find("pi.csv:1"), std::string::npos);
    EXPECT_NE(errorOf("id,N,Srho_x\n").find("pi.csv:1"), std::string::npos);
    EXPECT_NE(errorOf("id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_q\n").find("pi.csv:1:8"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string(kHeader)).find("no rows"), std::string::npos);
    EXPECT_NE(
        errorOf(std::string(kHeader) + "r,40,abc,1,1,1,1,1,0.4\n").find("pi.csv:2:3 (Srho_x)"),
        std::string::npos);
    EXPECT_NE(errorOf(std::string(kHeader) + "r,40,1,nan,1,1,1,1,0.4\n").find("pi.csv:2:4"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string(kHeader) + "r,40,1,1,1,1,1\n").find("pi.csv:2"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string(kHeader) + "r,140,1,1,1,1,1,1,1.4\n").find("[0, 100]"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string(kHeader) + "r,40,1.2,1,1,1,1,1,0.4\n").find("[-1, 1]"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string(kHeader) + "r,40,1,1,1,1,1,1,0.4\nr,40,1,1,1,1,1,1,0.4\n")
                  .find("duplicate id"),
              std::string::npos);
    // G_c that eq 6.3 cannot give: 0.30 against 0.40 ± rounding
    EXPECT_NE(errorOf(std::string(kHeader) + "r,40.0,1.0,1.0,1.0,1.0,1.0,1.0,0.30\n")
                  .find("pi.csv:2:9 (Gc)"),
              std::string::npos);
}

TEST(MatchStatisticsCsv, RoundTrip) {
    const auto t = srs::parseMatchStatisticsCsv(
        std::string(kHeader) +
            "a,12.5,0.5,0.25,-0.125,0.5,0.25,0.75,0.0442708\nb,30,0.8,0.6,,0.7,0.5,,0.195\n",
        "pi.csv");
    const auto again = srs::parseMatchStatisticsCsv(srs::matchStatisticsToCsv(t.rows), "again.csv");
    ASSERT_EQ(again.rows.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(again.rows[i].referenceId, t.rows[i].referenceId);
        EXPECT_EQ(again.rows[i].rho, t.rows[i].rho);
        EXPECT_EQ(again.rows[i].tau, t.rows[i].tau);
        EXPECT_EQ(again.rows[i].available, t.rows[i].available);
        EXPECT_DOUBLE_EQ(again.rows[i].gc, t.rows[i].gc);
    }
}
