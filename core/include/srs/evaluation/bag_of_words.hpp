#pragma once
// The bag-of-visual-words peer (DBoW-style): a vocabulary by k-means on the
// references' SURF descriptors, tf-idf weighted histograms, cosine similarity;
// the candidate is the best-scoring reference, accepted above a fixed score.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace srs {

class BagOfWords {
  public:
    /// Builds the vocabulary from the references' descriptors (each N_i x 64,
    /// CV_32F) by k-means++ seeded with `seed`, and indexes the references.
    BagOfWords(const std::vector<cv::Mat>& referenceDescriptors, int vocabularySize, int iterations,
               std::uint64_t seed);

    [[nodiscard]] int vocabularySize() const { return vocabulary_.rows; }
    /// L2-normalised tf-idf histogram of a descriptor set.
    [[nodiscard]] std::vector<float> histogram(const cv::Mat& descriptors) const;
    /// Cosine similarity of the query with every reference (in reference order).
    [[nodiscard]] std::vector<double> scores(const cv::Mat& queryDescriptors) const;

  private:
    [[nodiscard]] std::vector<int> words(const cv::Mat& descriptors) const;
    cv::Mat vocabulary_;                          ///< K x 64 word centres
    std::vector<float> idf_;                      ///< log(N / n_w)
    std::vector<std::vector<float>> references_;  ///< their histograms
};

}  // namespace srs
