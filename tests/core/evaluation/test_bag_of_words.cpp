// The bag-of-words peer on descriptor sets with known structure.
#include <gtest/gtest.h>

#include <random>

#include "srs/evaluation/bag_of_words.hpp"

namespace {
// n descriptors around the given cluster centres (unit-ish 64-D vectors)
cv::Mat around(const std::vector<cv::Mat>& centres, int n, std::mt19937_64& rng) {
    std::normal_distribution<float> noise(0.0f, 0.01f);
    cv::Mat out(n, 64, CV_32F);
    for (int i = 0; i < n; ++i) {
        const cv::Mat& c = centres[static_cast<std::size_t>(i) % centres.size()];
        for (int d = 0; d < 64; ++d)
            out.at<float>(i, d) = c.at<float>(0, d) + noise(rng);
    }
    return out;
}
}  // namespace

TEST(BagOfWords, FindsThePlaceWhoseWordsTheQueryShares) {
    std::mt19937_64 rng(3);
    std::normal_distribution<float> g(0.0f, 1.0f);
    std::vector<cv::Mat> centres(12);
    for (auto& c : centres) {
        c.create(1, 64, CV_32F);
        for (int d = 0; d < 64; ++d)
            c.at<float>(0, d) = g(rng);
        c /= cv::norm(c);
    }
    // three references, each made of its own four words
    std::vector<cv::Mat> refs;
    for (int r = 0; r < 3; ++r)
        refs.push_back(around({centres.begin() + 4 * r, centres.begin() + 4 * r + 4}, 80, rng));
    const srs::BagOfWords bow(refs, 12, 30, 7);
    EXPECT_EQ(bow.vocabularySize(), 12);
    const auto query =
        around({centres.begin() + 4, centres.begin() + 8}, 40, rng);  // reference 1's words
    const auto s = bow.scores(query);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_GT(s[1], 0.95);
    EXPECT_LT(s[0], 0.05);
    EXPECT_LT(s[2], 0.05);
    // deterministic for a seed
    const srs::BagOfWords again(refs, 12, 30, 7);
    EXPECT_EQ(again.scores(query), s);
}

TEST(BagOfWords, EmptyQueryScoresZeroAndNoDescriptorsIsAnError) {
    std::mt19937_64 rng(1);
    cv::Mat c(1, 64, CV_32F, cv::Scalar(0.125f));
    const srs::BagOfWords bow({around({c}, 10, rng), around({c}, 10, rng)}, 4, 5, 1);
    for (double x : bow.scores(cv::Mat()))
        EXPECT_DOUBLE_EQ(x, 0.0);
    EXPECT_ANY_THROW(srs::BagOfWords({cv::Mat()}, 4, 5, 1));
}
