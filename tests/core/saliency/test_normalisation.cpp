// N1, N2 and the entropy weight against small hand-computed examples.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "srs/saliency/entropy.hpp"
#include "srs/saliency/normalisation.hpp"

namespace {

TEST(N1, TwoPeaksHandComputed) {
    // Peaks 4 (global) and 2 on zeros. Scaled to M_g = 1: 1 and 0.5; m_av = 0.5 (the global
    // maximum is excluded), factor (1 - 0.5)^2 = 0.25: the peaks become 0.25 and 0.125.
    cv::Mat m = cv::Mat::zeros(7, 9, CV_32F);
    m.at<float>(2, 2) = 4.0f;
    m.at<float>(4, 6) = 2.0f;
    srs::N1Stats stats;
    const cv::Mat out = srs::normaliseN1(m, 1.0, 0.1, &stats);
    EXPECT_DOUBLE_EQ(stats.inputMax, 4.0);
    EXPECT_EQ(stats.localMaxima, 1);
    EXPECT_NEAR(stats.meanLocalMax, 0.5, 1e-7);
    EXPECT_NEAR(stats.factor, 0.25, 1e-7);
    EXPECT_NEAR(out.at<float>(2, 2), 0.25f, 1e-6);
    EXPECT_NEAR(out.at<float>(4, 6), 0.125f, 1e-6);
    EXPECT_EQ(out.at<float>(0, 0), 0.0f);
}

TEST(N1, PromotesAnIsolatedPeakOverManyEqualPeaks) {
    // Single peak: no other local maximum, m_av = 0, factor M_g^2 = 4 with M_g = 2 -> peak 8.
    cv::Mat single = cv::Mat::zeros(8, 8, CV_32F);
    single.at<float>(3, 3) = 5.0f;
    srs::N1Stats s1;
    const cv::Mat a = srs::normaliseN1(single, 2.0, 0.1, &s1);
    EXPECT_NEAR(a.at<float>(3, 3), 8.0f, 1e-5);
    // Three equal peaks 3, 3, 3 and the global 3.3: m_av = 3/3.3 M_g, a tiny factor.
    cv::Mat many = cv::Mat::zeros(8, 8, CV_32F);
    many.at<float>(1, 1) = 3.3f;
    many.at<float>(1, 5) = 3.0f;
    many.at<float>(5, 1) = 3.0f;
    many.at<float>(5, 5) = 3.0f;
    srs::N1Stats s2;
    const cv::Mat b = srs::normaliseN1(many, 2.0, 0.1, &s2);
    const double mav = 2.0 * 3.0 / 3.3;
    EXPECT_EQ(s2.localMaxima, 3);
    EXPECT_NEAR(s2.factor, (2.0 - mav) * (2.0 - mav), 1e-5);
    EXPECT_LT(b.at<float>(1, 1), 0.1f * a.at<float>(3, 3));
}

TEST(N1, LocalMaximaBelowThresholdAreIgnoredAndZeroMapStaysZero) {
    cv::Mat m = cv::Mat::zeros(6, 6, CV_32F);
    m.at<float>(1, 1) = 10.0f;
    m.at<float>(4, 4) = 0.5f;  // 5% of the maximum < 10% threshold
    srs::N1Stats s;
    (void)srs::normaliseN1(m, 1.0, 0.1, &s);
    EXPECT_EQ(s.localMaxima, 0);
    EXPECT_DOUBLE_EQ(s.factor, 1.0);
    const cv::Mat z = srs::normaliseN1(cv::Mat::zeros(4, 4, CV_32F), 1.0, 0.1);
    EXPECT_EQ(cv::countNonZero(z), 0);
}

TEST(N2, UniformMapVanishesInOneIteration) {
    // Uniform 10: 10 + 0.25*10 - 2.25*10 - 0.02*10 < 0 -> clamped to 0 everywhere.
    const cv::Mat m(20, 30, CV_32F, cv::Scalar(3.0));
    srs::N2Settings s;
    s.iterations = 1;
    const cv::Mat out = srs::normaliseN2(m, s);
    EXPECT_EQ(cv::countNonZero(out), 0);
}

TEST(N2, SinglePeakOneIterationHandComputed) {
    // A 1-pixel peak far from the border, scaled to 10. Excitation sigma tiny: the kernel is
    // [1]. Inhibition sigma 2 px: radius ceil(3 sigma) = 6, 1-D weights
    // k_i = e^(-i^2/8) / sum_{j=-6..6} e^(-j^2/8); the 2-D centre weight is k_0^2.
    // Peak after one pass: 10 + 0.25*10 - 2.25*10*k_0^2 - 0.02*10. Every other pixel:
    // 0 + 0 - (positive inhibition) - 0.2 < 0 -> 0.
    const int width = 30;
    cv::Mat m = cv::Mat::zeros(20, width, CV_32F);
    m.at<float>(10, 15) = 7.0f;
    srs::N2Settings s;
    s.iterations = 1;
    s.excitationSigma = 0.01 / width;
    s.inhibitionSigma = 2.0 / width;
    const cv::Mat out = srs::normaliseN2(m, s);
    double sum = 0.0;
    for (int j = -6; j <= 6; ++j)
        sum += std::exp(-j * j / 8.0);
    const double k0 = 1.0 / sum;                                               // about 0.1995
    const double expected = 10.0 + 0.25 * 10.0 - 2.25 * 10.0 * k0 * k0 - 0.2;  // about 11.41
    EXPECT_NEAR(out.at<float>(10, 15), expected, 1e-4);
    EXPECT_EQ(out.at<float>(10, 16), 0.0f);
    EXPECT_EQ(out.at<float>(9, 15), 0.0f);
    EXPECT_EQ(cv::countNonZero(out), 1);
}

TEST(N2, KernelIsTruncatedUnitSumGaussian) {
    const cv::Mat k = srs::n2GaussianKernel(1.0, 100);
    ASSERT_EQ(k.rows, 7);  // radius ceil(3 * 1) = 3
    EXPECT_NEAR(cv::sum(k)[0], 1.0, 1e-6);
    EXPECT_NEAR(k.at<float>(4) / k.at<float>(3), std::exp(-0.5), 1e-6);
    // Cut at radius 5 without renormalising: the mass beyond +-5 sigma/2 is lost.
    const cv::Mat cut = srs::n2GaussianKernel(10.0, 5);
    EXPECT_EQ(cut.rows, 11);
    double full = 0.0, kept = 0.0;
    for (int i = -30; i <= 30; ++i)
        full += std::exp(-i * i / 200.0);
    for (int i = -5; i <= 5; ++i)
        kept += std::exp(-i * i / 200.0);
    EXPECT_NEAR(cv::sum(cut)[0], kept / full, 1e-6);
}

TEST(Entropy, KnownHistograms) {
    // Half the pixels in bin 0, half in the last bin: 1 bit.
    cv::Mat half = cv::Mat::zeros(4, 4, CV_32F);
    half.rowRange(0, 2).setTo(1.0);
    EXPECT_NEAR(srs::histogramEntropy(half, 1.0, 256), 1.0, 1e-12);
    // Four equally filled bins: 2 bits; counts 8,4,2,2 of 16: 1/2*1 + 1/4*2 + 2*(1/8*3) = 1.75.
    cv::Mat quarters(1, 16, CV_32F);
    const float v4[4] = {0.05f, 0.3f, 0.55f, 0.8f};
    for (int i = 0; i < 16; ++i)
        quarters.at<float>(i) = v4[i % 4];
    EXPECT_NEAR(srs::histogramEntropy(quarters, 1.0, 4), 2.0, 1e-12);
    cv::Mat skewed(1, 16, CV_32F);
    for (int i = 0; i < 16; ++i)
        skewed.at<float>(i) = i < 8 ? 0.1f : i < 12 ? 0.3f : i < 14 ? 0.6f : 0.9f;
    EXPECT_NEAR(srs::histogramEntropy(skewed, 1.0, 4), 1.75, 1e-12);
    EXPECT_EQ(srs::histogramEntropy(cv::Mat::zeros(5, 5, CV_32F), 1.0, 256), 0.0);
}

}  // namespace
