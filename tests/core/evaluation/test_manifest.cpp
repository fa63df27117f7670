// Recognition and depth manifests: what is read, and every bad entry named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "srs/error.hpp"
#include "srs/evaluation/manifest.hpp"

namespace fs = std::filesystem;

namespace {

class ManifestDir {
  public:
    ManifestDir()
        : path_(fs::temp_directory_path() / ("srs-manifest-" + std::to_string(::getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_ / "a");
        const cv::Mat image(16, 16, CV_8UC3, cv::Scalar(10, 20, 30));
        for (const char* f : {"a/1.png", "a/2.png", "b.png", "t.png", "d.png"})
            cv::imwrite((path_ / f).string(), image);
    }
    ~ManifestDir() { fs::remove_all(path_); }
    fs::path write(const std::string& json) const {
        const auto p = path_ / "manifest.json";
        std::ofstream(p) << json;
        return p;
    }

  private:
    fs::path path_;
};

std::string errorOf(const ManifestDir& dir, const std::string& json) {
    try {
        (void)srs::readRecognitionManifest(dir.write(json));
    } catch (const srs::Error& e) {
        EXPECT_EQ(e.kind(), srs::ErrorKind::BadInput);
        return e.what();
    }
    return {};
}

const char* kGood = R"({"name": "toy", "kind": "recognition",
  "references": [{"id": "A", "frames": ["a/1.png", "a/2.png"]}, {"id": "B", "frames": ["b.png"], "place": "Bee"}],
  "tests": [{"id": "t1", "frames": ["t.png"], "expect": "A"},
            {"id": "t2", "frames": ["t.png"], "expect": ["A", "B"]},
            {"id": "n1", "frames": ["t.png"], "expect": null}],
  "parameters": {"decision": {"d_min": 0.02}}})";

}  // namespace

TEST(Manifest, ReadsReferencesTestsPlacesAndParameters) {
    ManifestDir dir;
    const auto m = srs::readRecognitionManifest(dir.write(kGood));
    EXPECT_EQ(m.name, "toy");
    ASSERT_EQ(m.references.size(), 2u);
    EXPECT_EQ(m.references[0].frames.size(), 2u);
    EXPECT_TRUE(m.references[0].frames[0].is_absolute());
    EXPECT_EQ(m.references[0].place, "A");  // default: the id
    EXPECT_EQ(m.references[1].place, "Bee");
    ASSERT_EQ(m.tests.size(), 3u);
    EXPECT_EQ(m.tests[0].expect, std::vector<std::string>{"A"});
    EXPECT_EQ(m.tests[1].expect.size(), 2u);
    EXPECT_TRUE(m.tests[2].expect.empty());  // a negative
    EXPECT_EQ(m.expectedPlaces(m.tests[1]), (std::vector<std::string>{"A", "Bee"}));
    EXPECT_NE(m.parametersJson.find("d_min"), std::string::npos);
}

TEST(Manifest, BadEntriesAreNamed) {
    ManifestDir dir;
    const std::string refs = R"("references": [{"id": "A", "frames": ["a/1.png"]}])";
    EXPECT_NE(
        errorOf(dir, R"({"kind": "recognition", )" + refs +
                         R"(, "tests": [{"id": "t", "frames": ["missing.png"], "expect": "A"}]})")
            .find("tests[0] (t): missing file"),
        std::string::npos);
    EXPECT_NE(errorOf(dir, R"({"kind": "recognition", )" + refs + R"(, "colour": 1})")
                  .find("unknown key \"colour\""),
              std::string::npos);
    EXPECT_NE(
        errorOf(
            dir,
            R"({"kind": "recognition", "references": [{"id": "A", "frames": ["b.png"]}, {"id": "A", "frames": ["b.png"]}]})")
            .find("duplicate id \"A\""),
        std::string::npos);
    EXPECT_NE(errorOf(dir, R"({"kind": "recognition", )" + refs +
                               R"(, "tests": [{"id": "t", "frames": ["t.png"], "expect": "Z"}]})")
                  .find("\"Z\", which is not a reference"),
              std::string::npos);
    EXPECT_NE(
        errorOf(
            dir,
            R"({"kind": "recognition", "references": [{"id": "A", "frames": ["b.png", "b.png", "b.png"]}]})")
            .find("one or two"),
        std::string::npos);
    EXPECT_NE(
        errorOf(dir, R"({"kind": "depth", )" + refs + "}").find("\"kind\" must be \"recognition\""),
        std::string::npos);
    EXPECT_NE(errorOf(dir, "{oops").find("not valid JSON"), std::string::npos);
    EXPECT_NE(errorOf(dir, R"({"kind": "recognition", )" + refs +
                               R"(, "tests": [{"id": "t", "frames": ["t.png"]}]})")
                  .find("\"expect\" is required"),
              std::string::npos);
    EXPECT_NE(
        errorOf(dir,
                R"({"kind": "recognition", )" + refs +
                    R"(, "tests": [{"id": "t", "frames": ["t.png"], "expect": "A", "note": 1}]})")
            .find("unknown key \"note\""),
        std::string::npos);
}

TEST(Manifest, DepthManifest) {
    ManifestDir dir;
    const auto m = srs::readDepthManifest(dir.write(
        R"({"kind": "depth", "pairs": [{"id": "p", "frames": ["a/1.png", "a/2.png"], "disparity": "d.png", "disparity_scale": 3, "invalid_value": 0}]})"));
    ASSERT_EQ(m.pairs.size(), 1u);
    EXPECT_DOUBLE_EQ(m.pairs[0].disparityScale, 3.0);
    EXPECT_THROW(
        (void)srs::readDepthManifest(dir.write(
            R"({"kind": "depth", "pairs": [{"id": "p", "frames": ["b.png"], "disparity": "d.png"}]})")),
        srs::Error);
}
