#include "srs/evaluation/bag_of_words.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <random>

#include "srs/error.hpp"
#include "srs/features/kmeans.hpp"

namespace srs {

BagOfWords::BagOfWords(const std::vector<cv::Mat>& referenceDescriptors, int vocabularySize,
                       int iterations, std::uint64_t seed) {
    cv::Mat all;
    for (const auto& d : referenceDescriptors)
        if (!d.empty())
            all.push_back(d);
    if (all.rows == 0)
        throwBadInput("bag of words: the references have no descriptors");
    const int k = std::min(vocabularySize, all.rows);
    vocabulary_ = kmeansPlusPlus(all, k, iterations, seed);
    // document frequencies over the references
    std::vector<int> df(static_cast<std::size_t>(k), 0);
    for (const auto& d : referenceDescriptors) {
        std::vector<char> seen(static_cast<std::size_t>(k), 0);
        for (int w : words(d))
            seen[static_cast<std::size_t>(w)] = 1;
        for (int w = 0; w < k; ++w)
            df[static_cast<std::size_t>(w)] += seen[static_cast<std::size_t>(w)];
    }
    idf_.resize(static_cast<std::size_t>(k));
    const double n = static_cast<double>(referenceDescriptors.size());
    for (int w = 0; w < k; ++w)
        idf_[static_cast<std::size_t>(w)] =
            static_cast<float>(std::log(n / std::max(1, df[static_cast<std::size_t>(w)])));
    for (const auto& d : referenceDescriptors)
        references_.push_back(histogram(d));
}

std::vector<int> BagOfWords::words(const cv::Mat& descriptors) const {
    std::vector<int> out;
    if (descriptors.empty())
        return out;
    cv::Mat dots = descriptors * vocabulary_.t();
    std::vector<float> cc(static_cast<std::size_t>(vocabulary_.rows));
    for (int c = 0; c < vocabulary_.rows; ++c)
        cc[static_cast<std::size_t>(c)] =
            static_cast<float>(vocabulary_.row(c).dot(vocabulary_.row(c)));
    for (int i = 0; i < descriptors.rows; ++i) {
        const float* d = dots.ptr<float>(i);
        int best = 0;
        for (int c = 1; c < vocabulary_.rows; ++c)
            if (cc[static_cast<std::size_t>(c)] - 2 * d[c] <
                cc[static_cast<std::size_t>(best)] - 2 * d[best])
                best = c;
        out.push_back(best);
    }
    return out;
}

std::vector<float> BagOfWords::histogram(const cv::Mat& descriptors) const {
    std::vector<float> h(idf_.size(), 0.0f);
    const auto w = words(descriptors);
    for (int x : w)
        h[static_cast<std::size_t>(x)] += 1.0f;
    double norm = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        h[i] = w.empty() ? 0.0f : h[i] / static_cast<float>(w.size()) * idf_[i];
        norm += static_cast<double>(h[i]) * h[i];
    }
    if (norm > 0)
        for (auto& v : h)
            v = static_cast<float>(v / std::sqrt(norm));
    return h;
}

std::vector<double> BagOfWords::scores(const cv::Mat& queryDescriptors) const {
    const auto q = histogram(queryDescriptors);
    std::vector<double> out;
    for (const auto& r : references_) {
        double s = 0;
        for (std::size_t i = 0; i < q.size(); ++i)
            s += static_cast<double>(q[i]) * r[i];
        out.push_back(s);
    }
    return out;
}

}  // namespace srs
