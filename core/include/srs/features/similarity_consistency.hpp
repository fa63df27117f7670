#pragma once
// Beyond the thesis (docs/real_photos.md): the matches of one place under a change of
// viewpoint turn their keypoints by about the same angle and scale them by about the same
// factor, while chance matches spread over all angles and scales. A Hough vote over
// (orientation difference, log2 scale ratio), as in Lowe (2004, sec 7.3), keeps the matches
// of the fullest bin, before the epipolar RANSAC.

#include <vector>

namespace srs {

struct SimilarityVote {
    std::vector<unsigned char> kept;  ///< per match: 1 = voted for the winning bin
    int keptCount = 0;
    int angleBin = 0;  ///< the winning bin; its centre is (bin + 0.5) × the width
    int scaleBin = 0;
    double turnDegrees = 0;  ///< the winning angle bin's centre, in (-180, 180]; 0 when off
    double zoom = 1;         ///< the winning scale bin's centre, as a ratio; 1 when off
    bool ran = false;        ///< false: both widths 0 (every match kept) or no matches
};

/// Each match votes for the two bins nearest its value in each dimension (four bins):
/// angleDifference in radians (any value; taken modulo 2π into angleBinDegrees-wide bins,
/// 360 / width rounded to a whole number of them), log2ScaleRatio in scaleBinOctaves-wide
/// bins (clamped to ±16 octaves). A width of 0 leaves that dimension out. The bin with
/// the most votes wins, ties to the smaller (angle, scale) bin; its voters are kept.
/// Deterministic; throws Error(BadInput) on lists of different lengths, a width below
/// 0 (or, when not 0, below 1° / 0.05 octave), or a non-finite value.
[[nodiscard]] SimilarityVote similarityConsistentMatches(const std::vector<float>& angleDifference,
                                                         const std::vector<float>& log2ScaleRatio,
                                                         double angleBinDegrees,
                                                         double scaleBinOctaves);

}  // namespace srs
