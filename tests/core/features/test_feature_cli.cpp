// Smoke tests of `srs features`, `srs match` and `srs repeatability` (skipped
// when the srs executable or the sample images are absent).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

int run(const std::string& arguments) {
    const std::string command = std::string(SRS_CLI_PATH) + " " + arguments + " > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readAll(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class FeatureCli : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!fs::exists(SRS_CLI_PATH))
            GTEST_SKIP() << "srs not built";
        samples = SRS_OPENCV_SAMPLES;
        if (!fs::exists(samples / "graf1.png"))
            GTEST_SKIP() << "opencv-doc samples absent";
        dir = fs::temp_directory_path() / ("srs_feature_cli_" + std::to_string(::getpid()));
        fs::create_directories(dir);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir, ignored);
    }
    fs::path samples;
    fs::path dir;
};

TEST_F(FeatureCli, FeaturesWritesJsonAndDrawing) {
    ASSERT_EQ(run("features " + (samples / "graf1.png").string() + " --channel V --json " +
                  (dir / "f.json").string() + " --draw " + (dir / "f.png").string()),
              0);
    const std::string json = readAll(dir / "f.json");
    EXPECT_NE(json.find("\"descriptor\""), std::string::npos);
    EXPECT_NE(json.find("\"surf_hessian_threshold\""), std::string::npos);  // parameters recorded
    EXPECT_TRUE(fs::exists(dir / "f.png"));
}

TEST_F(FeatureCli, BadInputExitsWithTwo) {
    EXPECT_EQ(run("features /nonexistent.png"), 2);
    EXPECT_EQ(run("features " + (samples / "graf1.png").string() + " --channel X"), 2);
    EXPECT_EQ(run("match " + (samples / "graf1.png").string() + " /nonexistent.png"), 2);
    EXPECT_EQ(run("repeatability /nonexistent/manifest.json"), 2);
}

TEST_F(FeatureCli, MatchWritesVerifiedCorrespondences) {
    ASSERT_EQ(run("match " + (samples / "graf1.png").string() + " " +
                  (samples / "graf3.png").string() + " --channel V --seed 3 --json " +
                  (dir / "m.json").string() + " --draw " + (dir / "m.png").string()),
              0);
    const std::string json = readAll(dir / "m.json");
    EXPECT_NE(json.find("\"verified\": true"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "m.png"));
}

// With the real-photo profile, srs match votes on turn and scale before RANSAC, as a
// comparison of scenes does: every verified match is one the vote kept, and some matches
// are left out (graf1 and graf3 have chance matches at other turns).
TEST_F(FeatureCli, MatchVotesOnTurnAndScaleWhenTheParametersAskForIt) {
    ASSERT_EQ(
        run("match " + (samples / "graf1.png").string() + " " + (samples / "graf3.png").string() +
            " --channel V --seed 3 --json " + (dir / "v.json").string() +
            " --params " SRS_SOURCE_DIR "/resources/params/real_photos.json"),
        0);
    const std::string json = readAll(dir / "v.json");
    EXPECT_NE(json.find("\"similarity_vote\": true"), std::string::npos);
    EXPECT_NE(json.find("\"kept_by_vote\": false"), std::string::npos);
    // each correspondence the vote left out is not verified
    int leftOut = 0;
    for (auto at = json.find("\"kept_by_vote\": false"); at != std::string::npos;
         at = json.find("\"kept_by_vote\": false", at + 1)) {
        const auto verified = json.find("\"verified\": ", at);
        ASSERT_NE(verified, std::string::npos);
        EXPECT_EQ(json.compare(verified + 12, 5, "false"), 0) << json.substr(at, 80);
        ++leftOut;
    }
    EXPECT_GT(leftOut, 0);
    // without the profile there is no vote and every match is kept
    ASSERT_EQ(
        run("match " + (samples / "graf1.png").string() + " " + (samples / "graf3.png").string() +
            " --channel V --json " + (dir / "n.json").string()),
        0);
    const std::string plain = readAll(dir / "n.json");
    EXPECT_NE(plain.find("\"similarity_vote\": false"), std::string::npos);
    EXPECT_EQ(plain.find("\"kept_by_vote\": false"), std::string::npos);
}

TEST_F(FeatureCli, RepeatabilityOnAOnePairManifest) {
    std::ofstream(dir / "manifest.json")
        << "{\"name\": \"t\", \"reference\": \"" << (samples / "graf1.png").string()
        << "\", \"images\": [{\"file\": \"" << (samples / "graf3.png").string()
        << "\", \"homography\": \"" << (samples / "H1to3p.xml").string() << "\"}]}";
    ASSERT_EQ(run("repeatability " + (dir / "manifest.json").string() +
                  " --surf-threshold 400 --json " + (dir / "r.json").string()),
              0);
    const std::string json = readAll(dir / "r.json");
    for (const char* key : {"\"surf\"", "\"sift\"", "\"akaze\"", "\"timing_ms\"",
                            "\"repeatability\"", "\"matching_score\""}) {
        EXPECT_NE(json.find(key), std::string::npos) << key;
    }
}

}  // namespace
