// `srs saliency <image> --out DIR`: the files and DIR/index.json the issue asks for.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

int run(const std::string& command) {
    return std::system((command + " >/dev/null 2>&1").c_str());
}

TEST(SaliencyCli, WritesEveryMapAndTheIndex) {
    const fs::path cli(SRS_CLI_PATH);
    if (!fs::exists(cli))
        GTEST_SKIP() << cli << " not built";
    const fs::path dir =
        fs::temp_directory_path() / ("srs_saliency_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // A 640x480 frame: red disc and a blue square on green noise; a proximity map.
    cv::Mat img(480, 640, CV_8UC3);
    cv::RNG rng(11);
    rng.fill(img, cv::RNG::UNIFORM, cv::Scalar(0, 110, 0), cv::Scalar(60, 256, 60));
    cv::circle(img, cv::Point(450, 160), 35, cv::Scalar(0, 0, 240), cv::FILLED);
    cv::rectangle(img, cv::Rect(100, 300, 60, 60), cv::Scalar(240, 0, 0), cv::FILLED);
    ASSERT_TRUE(cv::imwrite((dir / "frame.png").string(), img));
    cv::Mat prox(240, 320, CV_16U, cv::Scalar(1000));
    ASSERT_TRUE(cv::imwrite((dir / "prox.png").string(), prox));
    const fs::path out = dir / "out";
    ASSERT_EQ(run(cli.string() + " saliency " + (dir / "frame.png").string() + " --proximity " +
                  (dir / "prox.png").string() + " --out " + out.string()),
              0);
    std::ifstream in(out / "index.json");
    ASSERT_TRUE(in.good());
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const char* key :
         {"C_int", "C_ort", "C_col", "C_edge", "C_sky", "S_m", "S_dm", "L_m", "D_prox", "P_int_1",
          "P_int_8", "D_int_2_5", "D_col_4_8", "conspicuity_col", "L_m_colour", "roi_1_edges",
          "roi_1_dilated", "roi_1_filled"}) {
        ASSERT_TRUE(j["maps"].contains(key)) << key;
        EXPECT_TRUE(fs::exists(out / j["maps"][key].get<std::string>())) << key;
    }
    for (const char* key : {"int", "ort", "col", "edge", "sky"}) {
        EXPECT_TRUE(j["entropy_weights"][key].is_number()) << key;
    }
    EXPECT_TRUE(j["skyline"].is_null() || j["skyline"].is_array());
    EXPECT_EQ(j["size"][0], 640);
    EXPECT_EQ(j["size"][1], 480);
    EXPECT_FALSE(j["t_edge"].empty());
    EXPECT_TRUE(j["timing_ms"].is_object());
    EXPECT_TRUE(j["parameters"]["saliency"].is_object());
    // S_m, S_dm and L_m at the frame's resolution; L_m holds 16-bit labels matching "rois".
    const cv::Mat sm = cv::imread((out / "S_m.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(sm.size(), img.size());
    const cv::Mat labels = cv::imread((out / "L_m.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(labels.type(), CV_16UC1);
    EXPECT_EQ(labels.size(), img.size());
    double maxLabel = 0.0;
    cv::minMaxLoc(labels, nullptr, &maxLabel);
    ASSERT_FALSE(j["rois"].empty());
    EXPECT_EQ(static_cast<int>(maxLabel), j["rois"].back()["label"].get<int>());
    for (const auto& roi : j["rois"]) {
        const int label = roi["label"];
        EXPECT_EQ(cv::countNonZero(labels == label), roi["area"].get<int>());
        const cv::Rect box(roi["box"][0], roi["box"][1], roi["box"][2], roi["box"][3]);
        EXPECT_EQ(cv::countNonZero(labels(box) == label), roi["area"].get<int>());
    }
    // The red disc is inside an ROI.
    EXPECT_NE(labels.at<unsigned short>(160, 450), 0);
    // Bad input: exit code 2.
    EXPECT_EQ(WEXITSTATUS(run(cli.string() + " saliency " + (dir / "missing.png").string() +
                              " --out " + out.string())),
              2);
    fs::remove_all(dir);
}

}  // namespace
