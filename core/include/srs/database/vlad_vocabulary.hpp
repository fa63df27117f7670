#pragma once
// The global descriptor of a Scene cell for the shortlist index (beyond the
// thesis; docs/scale.md): VLAD (Jégou et al. 2010), the residuals of the cell's
// SURF descriptors, all channels pooled, to their nearest word, summed per word,
// each word's sum L2-normalised ("intra-normalisation", Arandjelović & Zisserman
// 2013), then the whole vector. Two cells are similar when the dot product of
// their vectors is high.
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "srs/parameters/shortlist_parameters.hpp"
#include "srs/scene/scene_cell.hpp"

namespace srs {

/// Version of the serialised vocabulary; a stored one of another version is refused.
inline constexpr std::uint32_t kVladFormatVersion = 1;

class VladVocabulary {
  public:
    VladVocabulary() = default;
    /// From its words (K x 64, CV_32F).
    explicit VladVocabulary(cv::Mat centres);

    /// k-means++ (seeded with 0) on at most parameters.trainingDescriptors of the
    /// cells' descriptors: every n-th of them in cell, channel and row order, so the
    /// vocabulary depends only on the cells and the parameters. Throws
    /// Error(BadInput) when the cells hold fewer descriptors than words.
    [[nodiscard]] static VladVocabulary train(const std::vector<const SceneCell*>& cells,
                                              const ShortlistParameters& parameters);

    [[nodiscard]] bool empty() const { return centres_.empty(); }
    [[nodiscard]] int words() const { return centres_.rows; }
    [[nodiscard]] std::size_t dimension() const {
        return static_cast<std::size_t>(centres_.rows) * static_cast<std::size_t>(centres_.cols);
    }
    [[nodiscard]] const cv::Mat& centres() const { return centres_; }
    /// FNV-1a of the format version and the words' bits: a vector made with
    /// another vocabulary is recognised as stale by it.
    [[nodiscard]] std::uint64_t hash() const { return hash_; }

    /// The cell's VLAD vector (dimension() floats, unit length; all zero for a
    /// cell without keypoints).
    [[nodiscard]] std::vector<float> describe(const SceneCell& cell) const;

    /// "SRSV" magic, version, K, D, then the words as little-endian floats.
    [[nodiscard]] std::string serialise() const;
    /// Throws Error(Corrupt) naming `source` for a damaged or foreign blob.
    [[nodiscard]] static VladVocabulary deserialise(std::string_view bytes,
                                                    std::string_view source);

  private:
    cv::Mat centres_;            ///< K x 64 words
    std::vector<float> norms2_;  ///< |word|^2
    std::uint64_t hash_ = 0;
};

}  // namespace srs
