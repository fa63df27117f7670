#include "srs/saliency/entropy.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "srs/error.hpp"

namespace srs {

double histogramEntropy(const cv::Mat& map, double rangeMax, int bins) {
    if (map.empty())
        return 0.0;
    if (map.type() != CV_32FC1 || bins < 1 || !(rangeMax > 0.0)) {
        throwBadInput("saliency: entropy needs a one-channel float map, bins >= 1, range > 0");
    }
    std::vector<long long> histogram(static_cast<size_t>(bins), 0);
    const double scale = bins / rangeMax;
    for (int y = 0; y < map.rows; ++y) {
        const float* v = map.ptr<float>(y);
        for (int x = 0; x < map.cols; ++x) {
            const int b = std::clamp(static_cast<int>(std::floor(v[x] * scale)), 0, bins - 1);
            ++histogram[static_cast<size_t>(b)];
        }
    }
    const double total = static_cast<double>(map.total());
    double h = 0.0;
    for (const long long n : histogram) {
        if (n == 0)
            continue;
        const double p = static_cast<double>(n) / total;
        h -= p * std::log2(p);
    }
    return h;
}

}  // namespace srs
