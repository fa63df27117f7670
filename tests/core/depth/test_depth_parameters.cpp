// The depth parameters' field list (describe): JSON keys, defaults, ranges.
#include <gtest/gtest.h>

#include <string>

#include "srs/error.hpp"
#include "srs/parameters.hpp"

namespace srs {
namespace {

TEST(DepthParameters, ReadFromJsonWithDefaults) {
    const Parameters p = parametersFromJson(
        R"({"depth": {"linkage": "ward", "z_max": 50, "camera_moves_right": false}})", "test");
    EXPECT_EQ(p.depth.linkage, AhcLinkage::Ward);
    EXPECT_EQ(p.depth.zMax, 50);
    EXPECT_EQ(p.depth.cameraMovesRight, SidewaysMotion::Left);  // the former flag's false
    EXPECT_EQ(Parameters{}.depth.cameraMovesRight, SidewaysMotion::Auto);
    EXPECT_EQ(parametersFromJson(R"({"depth": {"camera_moves_right": "auto"}})", "t")
                  .depth.cameraMovesRight,
              SidewaysMotion::Auto);
    EXPECT_EQ(parametersFromJson(R"({"depth": {"camera_moves_right": true}})", "t")
                  .depth.cameraMovesRight,
              SidewaysMotion::Right);
    EXPECT_NE(toJson(Parameters{}).find("\"camera_moves_right\": \"auto\""), std::string::npos);
    EXPECT_EQ(p.depth.clusterFraction, 0.2);  // thesis: 20-25%
    EXPECT_EQ(p.depth.omegaY, 0.0);           // App. B
    const std::string json = toJson(p);
    EXPECT_NE(json.find("\"linkage\": \"ward\""), std::string::npos);
    EXPECT_EQ(parametersFromJson(json, "round trip").depth.linkage, AhcLinkage::Ward);
}

TEST(DepthParameters, RejectsOutOfRangeValues) {
    EXPECT_THROW((void)parametersFromJson(R"({"depth": {"z_max": 0.5}})", "test"), Error);
    EXPECT_THROW((void)parametersFromJson(R"({"depth": {"linkage": "complete"}})", "test"), Error);
    EXPECT_THROW((void)parametersFromJson(R"({"depth": {"cluster_fraction": 0}})", "test"), Error);
}

TEST(DepthParameters, ChangeTheEncodingHash) {
    Parameters a, b;
    b.depth.linkage = AhcLinkage::Single;
    EXPECT_NE(encodingHash(a), encodingHash(b));
}

}  // namespace
}  // namespace srs
