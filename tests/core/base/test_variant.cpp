// Variant names of thesis sec 7.3 and the project's ablations.
#include <gtest/gtest.h>

#include "srs/error.hpp"
#include "srs/variant.hpp"

TEST(Variant, EveryNameParses) {
    for (const auto& name : srs::allVariantNames())
        EXPECT_EQ(srs::variantFromName(name).name, name);
    EXPECT_EQ(srs::allVariantNames().size(), 18u);
}

TEST(Variant, MasksFollowTheThesisDefinitions) {
    EXPECT_EQ(srs::variantFromName("dis_z").dimensions, (srs::DimensionMask{true, true, false}));
    EXPECT_EQ(srs::variantFromName("en_y").dimensions, (srs::DimensionMask{false, true, false}));
    // gs is the value channel V, sat S, hue H
    EXPECT_EQ(srs::variantFromName("dis_gs").channels, (srs::ChannelMask{true, true, false}));
    EXPECT_EQ(srs::variantFromName("en_hue").channels, (srs::ChannelMask{true, false, false}));
    EXPECT_EQ(srs::variantFromName("simp5").rule, srs::DecisionRule::Simple);
    EXPECT_DOUBLE_EQ(srs::variantFromName("simp10").simplePercent, 10.0);
    EXPECT_FALSE(srs::variantFromName("no_roi").useRoi);
    EXPECT_FALSE(srs::variantFromName("no_depth_weight").useDepthWeight);
    EXPECT_TRUE(srs::variantFromName("en_sat").changesEncoding());
    EXPECT_FALSE(srs::variantFromName("dis_x").changesEncoding());
}

TEST(Variant, ListsAndErrors) {
    EXPECT_EQ(srs::variantsFromList("srs,simp10,bow").size(), 3u);
    EXPECT_EQ(srs::variantsFromList("all").size(), 18u);
    EXPECT_THROW((void)srs::variantFromName("dis_w"), srs::Error);
    EXPECT_THROW((void)srs::variantsFromList("srs,,bow"), srs::Error);
    try {
        (void)srs::variantFromName("SRS");
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("simp10"), std::string::npos);  // lists the names
    }
}
