// Box filters and the integral image against direct sums and convolutions.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "features/synthetic_images.hpp"
#include "srs/error.hpp"
#include "srs/features/integral_image.hpp"
#include "srs/features/surf.hpp"

namespace srs {
namespace {

cv::Mat randomImage(int w, int h, int seed) {
    cv::Mat m(h, w, CV_8U);
    cv::RNG rng(seed);
    rng.fill(m, cv::RNG::UNIFORM, 0, 256);
    return m;
}

double directSum(const cv::Mat& m, int x, int y, int w, int h) {
    double s = 0;
    for (int yy = y; yy < y + h; ++yy) {
        for (int xx = x; xx < x + w; ++xx) {
            if (xx >= 0 && yy >= 0 && xx < m.cols && yy < m.rows) {
                s += m.at<unsigned char>(yy, xx);
            }
        }
    }
    return s;
}

// Correlation of the image with a kernel centred on (x, y).
double correlate(const cv::Mat& image, const cv::Mat& kernel, int x, int y) {
    const int half = kernel.rows / 2;
    double s = 0;
    for (int j = 0; j < kernel.rows; ++j) {
        for (int i = 0; i < kernel.cols; ++i) {
            s += kernel.at<double>(j, i) * image.at<unsigned char>(y - half + j, x - half + i);
        }
    }
    return s;
}

// The 9x9 kernels drawn in Bay et al. 2008, Fig. 1 (grey = 0), written out by hand.
cv::Mat paperDyy9() {
    cv::Mat k = cv::Mat::zeros(9, 9, CV_64F);
    for (int r = 0; r < 9; ++r) {
        for (int c = 2; c <= 6; ++c) {
            k.at<double>(r, c) = r < 3 ? 1 : (r < 6 ? -2 : 1);
        }
    }
    return k;
}
cv::Mat paperDxy9() {
    cv::Mat k = cv::Mat::zeros(9, 9, CV_64F);
    for (int r = 1; r <= 7; ++r) {
        for (int c = 1; c <= 7; ++c) {
            if (r == 4 || c == 4) {
                continue;
            }
            k.at<double>(r, c) = (r < 4) == (c < 4) ? 1 : -1;
        }
    }
    return k;
}

// Kernels of size L = 3l from the paper's description: Dyy lobes l tall and
// 2l - 1 wide; Dxy lobes l x l separated by a one-pixel cross.
cv::Mat genericDyy(int size) {
    const int l = size / 3;
    cv::Mat k = cv::Mat::zeros(size, size, CV_64F);
    const int c0 = (size - (2 * l - 1)) / 2;
    for (int r = 0; r < size; ++r) {
        for (int c = c0; c < c0 + 2 * l - 1; ++c) {
            k.at<double>(r, c) = (r / l == 1) ? -2 : 1;
        }
    }
    return k;
}
cv::Mat genericDxy(int size) {
    const int l = size / 3;
    const int centre = size / 2;
    cv::Mat k = cv::Mat::zeros(size, size, CV_64F);
    for (int r = centre - l; r <= centre + l; ++r) {
        for (int c = centre - l; c <= centre + l; ++c) {
            if (r == centre || c == centre) {
                continue;
            }
            k.at<double>(r, c) = (r < centre) == (c < centre) ? 1 : -1;
        }
    }
    return k;
}

TEST(IntegralImage, BoxSumsEqualDirectSumsIncludingClipping) {
    const cv::Mat image = randomImage(23, 17, 1);
    const IntegralImage integral(image);
    for (int y = -5; y < 20; y += 3) {
        for (int x = -6; x < 26; x += 4) {
            for (int h : {1, 2, 7}) {
                for (int w : {1, 3, 9}) {
                    ASSERT_EQ(integral.boxSum(x, y, w, h), directSum(image, x, y, w, h))
                        << x << "," << y << " " << w << "x" << h;
                }
            }
        }
    }
}

TEST(IntegralImage, RejectsColourImages) {
    EXPECT_THROW(IntegralImage(cv::Mat(4, 4, CV_8UC3)), Error);
}

TEST(BoxFilters, FilterSizesAreThePapers) {
    const int expected[4][4] = {
        {9, 15, 21, 27}, {15, 27, 39, 51}, {27, 51, 75, 99}, {51, 99, 147, 195}};
    for (int o = 0; o < 4; ++o) {
        for (int k = 0; k < 4; ++k) {
            EXPECT_EQ(surfFilterSize(o, k), expected[o][k]);
        }
    }
}

TEST(BoxFilters, GenericKernelsReproduceThePapersNineByNine) {
    EXPECT_EQ(cv::norm(genericDyy(9), paperDyy9(), cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(genericDxy(9), paperDxy9(), cv::NORM_INF), 0.0);
}

TEST(BoxFilters, EqualDirectConvolution) {
    const cv::Mat image = randomImage(70, 64, 7);
    const IntegralImage integral(image);
    for (int size : {9, 15, 21, 27, 39, 51}) {
        const cv::Mat dyy = size == 9 ? paperDyy9() : genericDyy(size);
        const cv::Mat dxx = dyy.t();
        const cv::Mat dxy = size == 9 ? paperDxy9() : genericDxy(size);
        const double area = static_cast<double>(size) * size;
        const int half = size / 2;
        for (int y = half; y < image.rows - half; y += 5) {
            for (int x = half; x < image.cols - half; x += 3) {
                const HessianBoxResponses r = hessianBoxResponses(integral, x, y, size);
                ASSERT_NEAR(r.dxx, correlate(image, dxx, x, y) / area, 1e-9) << size;
                ASSERT_NEAR(r.dyy, correlate(image, dyy, x, y) / area, 1e-9) << size;
                ASSERT_NEAR(r.dxy, correlate(image, dxy, x, y) / area, 1e-9) << size;
                const double det = r.dxx * r.dyy - 0.81 * r.dxy * r.dxy;  // eq 4, w = 0.9
                ASSERT_DOUBLE_EQ(r.determinant(), det);
            }
        }
    }
}

TEST(BoxFilters, DetectorMapEqualsDirectConvolution) {
    const cv::Mat image = randomImage(90, 80, 3);
    const IntegralImage integral(image);
    for (const auto& [size, step] :
         {std::pair{9, 1}, std::pair{15, 1}, std::pair{27, 2}, std::pair{51, 4}}) {
        const cv::Mat map = hessianDeterminantMap(integral, size, step);
        const cv::Mat dyy = genericDyy(size);
        const cv::Mat dxy = genericDxy(size);
        const double area = static_cast<double>(size) * size;
        const int half = size / 2;
        int checked = 0;
        for (int r = 0; r < map.rows; ++r) {
            for (int c = 0; c < map.cols; ++c) {
                const int x = c * step;
                const int y = r * step;
                const float v = map.at<float>(r, c);
                if (x < half || y < half || x >= image.cols - half || y >= image.rows - half) {
                    ASSERT_EQ(v, 0.0F);
                    continue;
                }
                const double xx = correlate(image, dyy.t(), x, y) / area;
                const double yy = correlate(image, dyy, x, y) / area;
                const double xy = correlate(image, dxy, x, y) / area;
                const double det = xx * yy - 0.81 * xy * xy;
                // float arithmetic: relative to the size of the terms
                ASSERT_NEAR(v, det, 1e-5 * (std::abs(xx * yy) + xy * xy) + 1e-6) << size;
                ++checked;
            }
        }
        EXPECT_GT(checked, 0);
    }
}

TEST(BoxFilters, BrightBlobHasPositiveDeterminantAndNegativeTrace) {
    // A bright Gaussian blob: both second derivatives negative at its centre.
    cv::Mat image(41, 41, CV_8U, cv::Scalar(20));
    for (int y = 0; y < 41; ++y) {
        for (int x = 0; x < 41; ++x) {
            const double d2 = (x - 20) * (x - 20) + (y - 20) * (y - 20);
            image.at<unsigned char>(y, x) =
                cv::saturate_cast<unsigned char>(20 + 200 * std::exp(-d2 / (2 * 3.0 * 3.0)));
        }
    }
    const IntegralImage integral(image);
    const HessianBoxResponses r = hessianBoxResponses(integral, 20, 20, 15);
    EXPECT_LT(r.dxx, 0);
    EXPECT_LT(r.dyy, 0);
    EXPECT_NEAR(r.dxy, 0, 1e-9);  // symmetric
    EXPECT_GT(r.determinant(), 0);
}

TEST(HaarResponse, SignsFollowTheImageAxes) {
    cv::Mat ramp(20, 20, CV_8U);
    for (int y = 0; y < 20; ++y) {
        for (int x = 0; x < 20; ++x) {
            ramp.at<unsigned char>(y, x) = static_cast<unsigned char>(10 * x);
        }
    }
    const IntegralImage integral(ramp);
    const HaarResponse h = haarResponse(integral, 10, 10, 2);
    // Right columns 11, 12 minus left 8, 9 over 5 rows: 30 per pixel over 2x5 pixels.
    EXPECT_DOUBLE_EQ(h.dx, 10 * 30.0);
    EXPECT_DOUBLE_EQ(h.dy, 0.0);
}

}  // namespace
}  // namespace srs
