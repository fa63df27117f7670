#include "srs/features/kmeans.hpp"

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace srs {

cv::Mat kmeansPlusPlus(const cv::Mat& data, int k, int iterations, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const int n = data.rows;
    cv::Mat centres(k, data.cols, CV_32F);
    std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::max());
    auto dist2 = [&](int i, const float* c) {
        const float* x = data.ptr<float>(i);
        double s = 0;
        for (int d = 0; d < data.cols; ++d)
            s += (x[d] - c[d]) * (x[d] - c[d]);
        return s;
    };
    data.row(static_cast<int>(rng() % static_cast<std::uint64_t>(n))).copyTo(centres.row(0));
    for (int c = 1; c < k; ++c) {
        double total = 0;
        for (int i = 0; i < n; ++i) {
            nearest[static_cast<std::size_t>(i)] =
                std::min(nearest[static_cast<std::size_t>(i)], dist2(i, centres.ptr<float>(c - 1)));
            total += nearest[static_cast<std::size_t>(i)];
        }
        double r = std::uniform_real_distribution<double>(0, total)(rng);
        int chosen = n - 1;
        for (int i = 0; i < n; ++i) {
            r -= nearest[static_cast<std::size_t>(i)];
            if (r <= 0) {
                chosen = i;
                break;
            }
        }
        data.row(chosen).copyTo(centres.row(c));
    }
    std::vector<int> label(static_cast<std::size_t>(n), -1);
    for (int it = 0; it < iterations; ++it) {
        bool changed = false;
        // assignment: |x - c|² = |x|² - 2 x·c + |c|², the dot products by one GEMM
        cv::Mat dots = data * centres.t();
        std::vector<float> cc(static_cast<std::size_t>(k));
        for (int c = 0; c < k; ++c)
            cc[static_cast<std::size_t>(c)] =
                static_cast<float>(centres.row(c).dot(centres.row(c)));
        for (int i = 0; i < n; ++i) {
            const float* d = dots.ptr<float>(i);
            int best = 0;
            float bestValue = cc[0] - 2 * d[0];
            for (int c = 1; c < k; ++c) {
                const float v = cc[static_cast<std::size_t>(c)] - 2 * d[c];
                if (v < bestValue) {
                    bestValue = v;
                    best = c;
                }
            }
            if (label[static_cast<std::size_t>(i)] != best)
                changed = true;
            label[static_cast<std::size_t>(i)] = best;
        }
        if (!changed)
            break;
        cv::Mat sums = cv::Mat::zeros(k, data.cols, CV_64F);
        std::vector<int> counts(static_cast<std::size_t>(k), 0);
        for (int i = 0; i < n; ++i) {
            const int c = label[static_cast<std::size_t>(i)];
            ++counts[static_cast<std::size_t>(c)];
            const float* x = data.ptr<float>(i);
            double* s = sums.ptr<double>(c);
            for (int d = 0; d < data.cols; ++d)
                s[d] += x[d];
        }
        for (int c = 0; c < k; ++c) {
            if (counts[static_cast<std::size_t>(c)] == 0)
                continue;  // keep an empty word where it is
            for (int d = 0; d < data.cols; ++d)
                centres.at<float>(c, d) =
                    static_cast<float>(sums.at<double>(c, d) / counts[static_cast<std::size_t>(c)]);
        }
    }
    return centres;
}

int nearestCentre(const float* x, const cv::Mat& centres, const std::vector<float>& centreNorms2) {
    int best = 0;
    float bestValue = std::numeric_limits<float>::max();
    for (int c = 0; c < centres.rows; ++c) {
        const float* m = centres.ptr<float>(c);
        float dot = 0;
        for (int d = 0; d < centres.cols; ++d)
            dot += x[d] * m[d];
        const float v = centreNorms2[static_cast<std::size_t>(c)] - 2 * dot;
        if (v < bestValue) {
            bestValue = v;
            best = c;
        }
    }
    return best;
}

}  // namespace srs
