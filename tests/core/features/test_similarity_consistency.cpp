// The Hough vote over (orientation difference, log2 scale ratio) that keeps the matches
// of one similarity before RANSAC (similarity_consistency.hpp; Lowe 2004, sec 7.3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "srs/error.hpp"
#include "srs/features/similarity_consistency.hpp"

namespace srs {
namespace {

float degrees(double d) {
    return static_cast<float>(d * std::numbers::pi / 180.0);
}

TEST(SimilarityVote, EachMatchVotesForItsTwoNearestBins) {
    // 30° bins, centres at 15°, 45°, ...: 10° and 5° vote for bins 11 and 0, 40° for 0 and 1,
    // 100° for 2 and 3 (by hand). Bin 0 has three votes: 10°, 40° and 5° are kept.
    const std::vector<float> turn{degrees(10), degrees(40), degrees(100), degrees(5)};
    const std::vector<float> zoom(4, 0.0F);
    const SimilarityVote v = similarityConsistentMatches(turn, zoom, 30, 0);
    EXPECT_TRUE(v.ran);
    EXPECT_EQ(v.angleBin, 0);
    EXPECT_EQ(v.keptCount, 3);
    EXPECT_EQ(v.kept, (std::vector<unsigned char>{1, 1, 0, 1}));
}

TEST(SimilarityVote, AnglesWrapAroundAndTiesGoToTheSmallerBin) {
    // 355°, -5° (= 355°), 5° and 725° (= 5°) all vote for bins 11 and 0: a tie of 4, won by
    // bin 0. 190° votes for bins 5 and 6, 200° for 6 and 7.
    const std::vector<float> turn{degrees(355), degrees(-5),  degrees(5),
                                  degrees(190), degrees(200), degrees(725)};
    const SimilarityVote v = similarityConsistentMatches(turn, std::vector<float>(6, 0.0F), 30, 0);
    EXPECT_EQ(v.angleBin, 0);
    EXPECT_EQ(v.kept, (std::vector<unsigned char>{1, 1, 1, 0, 0, 1}));
}

TEST(SimilarityVote, ScaleSeparatesMatchesOfTheSameTurn) {
    // one-octave bins, one turn: ratios 2 and 2.2 (log2 1 and 1.14) both vote for scale bins
    // 0 and 1, ratios 1/4 and 1/5 (log2 -2 and -2.32) for bins -3 and -2. Four bins of two
    // votes each: the smallest, -3, wins.
    const std::vector<float> turn(4, 0.0F);
    const std::vector<float> zoom{1.0F, 1.14F, -2.0F, -2.32F};
    const SimilarityVote v = similarityConsistentMatches(turn, zoom, 0, 1);
    EXPECT_EQ(v.scaleBin, -3);
    EXPECT_EQ(v.kept, (std::vector<unsigned char>{0, 0, 1, 1}));
    // a third match at ratio 2.1 (log2 1.07: bins 0 and 1) makes bin 0 the fullest
    const SimilarityVote w =
        similarityConsistentMatches({0, 0, 0, 0, 0}, {1.0F, 1.14F, -2.0F, -2.32F, 1.07F}, 0, 1);
    EXPECT_EQ(w.kept, (std::vector<unsigned char>{1, 1, 0, 0, 1}));
}

TEST(SimilarityVote, KeepsAPlantedSimilarityAndFewChanceMatches) {
    // 40 matches of one view change (turned 20° ± 3°, scaled 1.5 × 2^±0.1) among 60 chance
    // matches spread over every turn and ±3 octaves. A chance match is kept only when it
    // falls in the winning cell's window, 2 bins wide in each dimension: 60° of 360 and 2
    // of 6 octaves, 1/18 of them, about 3.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> jitterTurn(20, 1.5), jitterZoom(std::log2(1.5), 0.05);
    std::uniform_real_distribution<double> anyTurn(-180, 180), anyZoom(-3, 3);
    std::vector<float> turn, zoom;
    for (int i = 0; i < 100; ++i) {
        const bool planted = i % 5 < 2;  // 40 of the 100, interleaved
        turn.push_back(degrees(planted ? jitterTurn(rng) : anyTurn(rng)));
        zoom.push_back(static_cast<float>(planted ? jitterZoom(rng) : anyZoom(rng)));
    }
    const SimilarityVote v = similarityConsistentMatches(turn, zoom, 30, 1);
    int plantedKept = 0, chanceKept = 0;
    for (int i = 0; i < 100; ++i)
        (i % 5 < 2 ? plantedKept : chanceKept) += v.kept[static_cast<std::size_t>(i)];
    EXPECT_EQ(plantedKept, 40);
    EXPECT_LE(chanceKept, 10);
    EXPECT_EQ(v.keptCount, plantedKept + chanceKept);
    // the same input gives the same vote
    EXPECT_EQ(similarityConsistentMatches(turn, zoom, 30, 1).kept, v.kept);
}

TEST(SimilarityVote, OffOrEmptyKeepsEverything) {
    const SimilarityVote off = similarityConsistentMatches({0.1F, 2.0F}, {0.0F, 3.0F}, 0, 0);
    EXPECT_FALSE(off.ran);
    EXPECT_EQ(off.kept, (std::vector<unsigned char>{1, 1}));
    const SimilarityVote none = similarityConsistentMatches({}, {}, 30, 1);
    EXPECT_FALSE(none.ran);
    EXPECT_EQ(none.keptCount, 0);
}

TEST(SimilarityVote, BadInputIsRefusedByName) {
    const auto message = [](auto&& f) {
        try {
            f();
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::BadInput);
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message([] {
                  (void)similarityConsistentMatches({0.0F}, {}, 30, 1);
              }).find("1 angle differences but 0 scale ratios"),
              std::string::npos);
    EXPECT_NE(message([] {
                  (void)similarityConsistentMatches({NAN}, {0.0F}, 30, 1);
              }).find("match 0 is not finite"),
              std::string::npos);
    EXPECT_NE(message([] {
                  (void)similarityConsistentMatches({0.0F}, {0.0F}, 0.5, 1);
              }).find("angle bin"),
              std::string::npos);
    EXPECT_NE(message([] {
                  (void)similarityConsistentMatches({0.0F}, {0.0F}, 30, -1);
              }).find("scale bin"),
              std::string::npos);
}

}  // namespace
}  // namespace srs
