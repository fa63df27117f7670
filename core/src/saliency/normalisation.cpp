#include "srs/saliency/normalisation.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"

namespace srs {

double meanOfLocalMaxima(const cv::Mat& map, double globalMax, double threshold, int* count) {
    CV_Assert(map.type() == CV_32FC1);
    // A pixel is a local maximum when it equals the maximum of its 3x3 neighbourhood (the
    // border repeated outside the map).
    cv::Mat neighbourhoodMax;
    cv::dilate(map, neighbourhoodMax, cv::Mat(), cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < map.rows; ++y) {
        const float* v = map.ptr<float>(y);
        const float* m = neighbourhoodMax.ptr<float>(y);
        for (int x = 0; x < map.cols; ++x) {
            if (v[x] >= m[x] && v[x] >= threshold && v[x] < globalMax) {
                sum += v[x];
                ++n;
            }
        }
    }
    if (count != nullptr)
        *count = n;
    return n > 0 ? sum / n : 0.0;
}

void normaliseN1Into(const cv::Mat& map, cv::Mat& out, double mg, double localMaxThreshold,
                     N1Stats* stats) {
    if (map.empty() || map.type() != CV_32FC1) {
        throwBadInput("saliency: N1 needs a non-empty one-channel float map");
    }
    double hi = 0.0;
    cv::minMaxLoc(map, nullptr, &hi);
    N1Stats s;
    s.inputMax = hi;
    if (!(hi > kN1MinimumContrast)) {
        out.create(map.size(), CV_32F);
        out.setTo(0.0);
    } else {
        // Local maxima are found on the input: scaling by M_g / max does not move them. The
        // global maximum itself is excluded from m_av (Itti 1998: "its other local maxima").
        const double scale = mg / hi;
        int count = 0;
        const double mean = meanOfLocalMaxima(map, hi, localMaxThreshold * hi, &count);
        s.meanLocalMax = mean * scale;
        s.localMaxima = count;
        s.factor = (mg - s.meanLocalMax) * (mg - s.meanLocalMax);
        map.convertTo(out, CV_32F, scale * s.factor);
        cv::max(out, 0.0, out);
    }
    if (stats != nullptr)
        *stats = s;
}

cv::Mat normaliseN1(const cv::Mat& map, double mg, double localMaxThreshold, N1Stats* stats) {
    cv::Mat out;
    normaliseN1Into(map, out, mg, localMaxThreshold, stats);
    return out;
}

cv::Mat n2GaussianKernel(double sigma, int maxRadius) {
    // Unit sum over radius ceil(3 sigma); then cut at maxRadius WITHOUT renormalising, so a
    // kernel wider than the map loses the mass that falls outside (as the Saliency Toolbox's
    // maxhw cut does).
    const int full = std::max(0, static_cast<int>(std::ceil(3.0 * sigma)));
    double sum = 0.0;
    for (int i = -full; i <= full; ++i)
        sum += std::exp(-0.5 * i * i / (sigma * sigma));
    const int radius = std::max(0, std::min(full, maxRadius));
    cv::Mat k(2 * radius + 1, 1, CV_32F);
    for (int i = -radius; i <= radius; ++i) {
        k.at<float>(i + radius) =
            static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)) / sum);
    }
    return k;
}

cv::Mat normaliseN2(const cv::Mat& map, const N2Settings& s) {
    if (map.empty() || map.type() != CV_32FC1) {
        throwBadInput("saliency: N2 needs a non-empty one-channel float map");
    }
    double hi = 0.0;
    cv::minMaxLoc(map, nullptr, &hi);
    cv::Mat m;
    if (!(hi > 0.0))
        return cv::Mat::zeros(map.size(), CV_32F);
    map.convertTo(m, CV_32F, s.inputMax / hi);
    cv::max(m, 0.0, m);
    const double sigmaEx = s.excitationSigma * map.cols;
    const double sigmaInh = s.inhibitionSigma * map.cols;
    // Both kernels are cut at half the smaller map side minus one (Saliency Toolbox's maxhw).
    const int maxRadius = std::max(0, std::min(map.rows, map.cols) / 2 - 1);
    const cv::Mat ex = n2GaussianKernel(sigmaEx, maxRadius);
    const cv::Mat in = n2GaussianKernel(sigmaInh, maxRadius);
    const double cEx2 = s.excitation * s.excitation;
    const double cInh2 = s.inhibition * s.inhibition;
    cv::Mat excitation, inhibition;
    for (int it = 0; it < s.iterations; ++it) {
        double current = 0.0;
        cv::minMaxLoc(m, nullptr, &current);
        cv::sepFilter2D(m, excitation, CV_32F, ex, ex, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
        cv::sepFilter2D(m, inhibition, CV_32F, in, in, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
        m = m + cEx2 * excitation - cInh2 * inhibition - s.globalInhibition * current;
        cv::max(m, 0.0, m);
    }
    return m;
}

}  // namespace srs
