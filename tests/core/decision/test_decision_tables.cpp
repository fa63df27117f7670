// Π_s, Δ_s and Ξ_s as files, on the thesis Appendix C.2 table
// (resources/demo/appendix_c2.csv): expectations are the thesis numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "srs/decision/decision_tables.hpp"
#include "srs/decision/match_statistics_csv.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/parameters.hpp"

namespace {

const std::filesystem::path kTable =
    std::filesystem::path(SRS_SOURCE_DIR) / "resources" / "demo" / "appendix_c2.csv";

// Ξ_s = [12.0 0.57 0.31 0.60 0.39 0.25 0.58], D_t = 0.054 (thesis App. C.2, printed to 2-3 digits)
constexpr double kXi[7] = {12.0, 0.57, 0.31, 0.60, 0.39, 0.25, 0.58};
constexpr double kDt = 0.054;

srs::DecisionTrace appendixC2() {
    return srs::decideScene(srs::readMatchStatisticsCsv(kTable).rows, srs::DecisionParameters{});
}

std::vector<std::vector<std::string>> cells(const std::string& csv) {
    std::vector<std::vector<std::string>> out;
    std::istringstream lines(csv);
    std::string line;
    while (std::getline(lines, line)) {
        std::vector<std::string> row;
        std::size_t start = 0;
        while (true) {
            const auto comma = line.find(',', start);
            row.push_back(
                line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
            if (comma == std::string::npos)
                break;
            start = comma + 1;
        }
        out.push_back(row);
    }
    return out;
}

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct TempDir {
    std::filesystem::path path;
    TempDir() {
        path = std::filesystem::temp_directory_path() /
               ("srs-decision-tables-" +
                std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

}  // namespace

TEST(DecisionTables, AppendixC2DecisionIsTheThesisOne) {
    const auto t = appendixC2();
    ASSERT_EQ(t.pi.size(), 2u);
    EXPECT_EQ(t.decision, srs::SceneDecision::Reject);
    EXPECT_NEAR(t.dT, kDt, 0.0005);
}

TEST(DecisionTables, XiCsvIsOneRowOfTheSevenThesisValues) {
    const auto rows = cells(srs::xiToCsv(appendixC2()));
    ASSERT_EQ(rows.size(), 2u);
    const std::vector<std::string> header = {"N%Xi",   "Srho_x", "Srho_y", "Srho_z",
                                             "Ktau_x", "Ktau_y", "Ktau_z"};
    EXPECT_EQ(rows[0], header);
    ASSERT_EQ(rows[1].size(), 7u);
    for (int i = 0; i < 7; ++i)
        EXPECT_NEAR(std::stod(rows[1][i]), kXi[i], 1e-9) << "entry " << i;
}

TEST(DecisionTables, XiCsvWritesInactiveEntriesAsEmptyCells) {
    // a single-frame scene: z unavailable, so Sρz and Kτz of Ξ_s are NaN
    srs::MatchStatisticRow r;
    r.referenceId = "flat";
    r.place = "flat";
    r.nPercent = 30.0;
    r.rho = {0.8, 0.6, 0.0};
    r.tau = {0.7, 0.5, 0.0};
    r.available = {true, true, false};
    const auto t = srs::decideScene({r}, srs::DecisionParameters{});
    ASSERT_TRUE(std::isnan(t.xi.rho[2]));
    const auto rows = cells(srs::xiToCsv(t));
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_EQ(rows[1].size(), 7u);
    EXPECT_EQ(rows[1][0], "30");
    EXPECT_EQ(rows[1][1], "0.8");
    EXPECT_EQ(rows[1][3], "");
    EXPECT_EQ(rows[1][6], "");
}

TEST(DecisionTables, DeltaCsvListsBothRowsWithTheirPiRows) {
    const auto t = appendixC2();
    const auto rows = cells(srs::deltaToCsv(t));
    ASSERT_EQ(rows.size(), 3u);  // header + the two Δ_s rows of App. C.2
    const std::vector<std::string> header = {"rank",   "pi_row", "id",     "N%",
                                             "Srho_x", "Srho_y", "Srho_z", "Ktau_x",
                                             "Ktau_y", "Ktau_z", "Gc"};
    EXPECT_EQ(rows[0], header);
    // by decreasing G_c: ref4 (G_c 0.035) is row 1 of the table, ref-second (0.021) row 2
    EXPECT_EQ(rows[1][0], "1");
    EXPECT_EQ(rows[1][1], "1");
    EXPECT_EQ(rows[1][2], "ref4");
    EXPECT_NEAR(std::stod(rows[1][3]), 12.0, 1e-9);
    EXPECT_NEAR(std::stod(rows[1][4]), 0.57, 1e-9);
    EXPECT_NEAR(std::stod(rows[1][10]), 0.035, 0.0005);
    EXPECT_EQ(rows[2][0], "2");
    EXPECT_EQ(rows[2][1], "2");
    EXPECT_EQ(rows[2][2], "ref-second");
    EXPECT_NEAR(std::stod(rows[2][3]), 11.0, 1e-9);
    EXPECT_NEAR(std::stod(rows[2][9]), 0.58, 1e-9);
    // G_c recomputed by eq 6.3 from the rounded row: 0.0202, printed 0.021 in the thesis
    EXPECT_NEAR(std::stod(rows[2][10]), 0.021, 0.001);
}

TEST(DecisionTables, EmptyDeltaIsTheHeaderOnly) {
    srs::MatchStatisticRow r;
    r.referenceId = "ref2";
    r.nPercent = 3.8;  // App. C.3.1: below t_%, Δ_s empty
    r.rho = {0.37, 0.70, 0.44};
    r.tau = {0.28, 0.61, 0.41};
    const auto t = srs::decideScene({r}, srs::DecisionParameters{});
    ASSERT_TRUE(t.delta.empty());
    EXPECT_EQ(cells(srs::deltaToCsv(t)).size(), 1u);
}

TEST(DecisionTables, JsonCarriesTheThreeTablesTheDecisionAndTheParameters) {
    const auto t = appendixC2();
    srs::Parameters parameters;
    parameters.features.dRatio = 0.7;  // a non-default value must come through
    const auto j = nlohmann::json::parse(srs::decisionTablesToJson(
        t, srs::toJson(parameters), R"({"test": "c2", "database": "thesis"})"));
    EXPECT_EQ(j["test"], "c2");
    EXPECT_EQ(j["database"], "thesis");
    EXPECT_EQ(j["decision"], "REJECT");
    EXPECT_NEAR(j["D_t"].get<double>(), kDt, 0.0005);
    ASSERT_EQ(j["pi"].size(), 2u);
    EXPECT_EQ(j["pi"][0]["id"], "ref4");
    EXPECT_EQ(j["pi"][1]["id"], "ref-second");
    EXPECT_EQ(j["delta"], nlohmann::json::array({"ref4", "ref-second"}));
    EXPECT_EQ(j["delta_rows"], nlohmann::json::array({1, 2}));
    ASSERT_EQ(j["xi"].size(), 7u);
    ASSERT_EQ(j["xi_columns"].size(), 7u);
    EXPECT_EQ(j["xi_columns"][0], "N%Xi");
    for (int i = 0; i < 7; ++i)
        EXPECT_NEAR(j["xi"][i].get<double>(), kXi[i], 1e-9) << "entry " << i;
    EXPECT_DOUBLE_EQ(j["parameters"]["features"]["d_ratio"].get<double>(), 0.7);
    EXPECT_TRUE(j["parameters"].contains("decision"));
    EXPECT_FALSE(j["explanation"].get<std::string>().empty());
}

TEST(DecisionTables, JsonWithoutParametersRecordsTheDecisionParameters) {
    const auto j = nlohmann::json::parse(srs::decisionTablesToJson(appendixC2()));
    ASSERT_TRUE(j["parameters"].contains("decision"));
    EXPECT_FALSE(j["parameters"].contains("features"));
}

TEST(DecisionTables, BadJsonArgumentsAreNamed) {
    const auto t = appendixC2();
    try {
        (void)srs::decisionTablesToJson(t, "{not json");
        FAIL() << "no error";
    } catch (const srs::Error& e) {
        EXPECT_EQ(e.kind(), srs::ErrorKind::BadInput);
        EXPECT_NE(std::string(e.what()).find("parameters"), std::string::npos);
    }
    EXPECT_THROW((void)srs::decisionTablesToJson(t, {}, "[1, 2]"), srs::Error);
}

TEST(DecisionTables, WrittenFilesReadBack) {
    const TempDir dir;
    const auto t = appendixC2();
    const auto files =
        srs::writeDecisionTables(t, dir.path / "out", srs::toJson(srs::Parameters{}));
    EXPECT_EQ(files.pi, dir.path / "out" / "pi.csv");
    // Π_s parsed back equals the rows (the given Gc agrees with eq 6.3)
    const auto back = srs::readMatchStatisticsCsv(files.pi);
    ASSERT_EQ(back.rows.size(), t.pi.size());
    for (std::size_t i = 0; i < t.pi.size(); ++i) {
        EXPECT_EQ(back.rows[i].referenceId, t.pi[i].referenceId);
        EXPECT_DOUBLE_EQ(back.rows[i].nPercent, t.pi[i].nPercent);
        for (int k = 0; k < 3; ++k) {
            EXPECT_DOUBLE_EQ(back.rows[i].rho[k], t.pi[i].rho[k]);
            EXPECT_DOUBLE_EQ(back.rows[i].tau[k], t.pi[i].tau[k]);
            EXPECT_EQ(back.rows[i].available[k], t.pi[i].available[k]);
        }
        EXPECT_NEAR(back.rows[i].gc, t.pi[i].gc, 1e-9);
    }
    EXPECT_EQ(readText(files.delta), srs::deltaToCsv(t));
    EXPECT_EQ(readText(files.xi), srs::xiToCsv(t));
    const auto j = nlohmann::json::parse(readText(files.json));
    EXPECT_EQ(j["decision"], "REJECT");
    EXPECT_TRUE(j["parameters"].contains("saliency"));
}

TEST(DecisionTables, UnwritableDirectoryIsNamed) {
    const TempDir dir;
    std::filesystem::create_directories(dir.path);
    const auto blocker = dir.path / "a-file";
    std::ofstream(blocker) << "x";
    try {
        (void)srs::writeDecisionTables(appendixC2(), blocker / "tables");
        FAIL() << "no error";
    } catch (const srs::Error& e) {
        EXPECT_EQ(e.kind(), srs::ErrorKind::Io);
        EXPECT_NE(std::string(e.what()).find((blocker / "tables").string()), std::string::npos);
    }
}
