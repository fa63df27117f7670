#pragma once
// Distractor scenes for the scale experiments (issue 18, docs/scale.md): real
// photos, each distractor a different random view of one of them (a crop,
// rotation, mirror and change of light), encoded by the full encoder as a
// single-frame scene. Distractor i depends only on (the source list, seed, i).
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace srs {

struct DistractorView {
    cv::Mat image;       ///< BGR, at most the source's size
    std::size_t source;  ///< index into the sources
    std::string recipe;  ///< the view in words (stored as the scene's notes)
};

/// Distractor `index` of `seed` from `sources` (BGR images): source
/// h mod |sources| (h a hash of seed and index); a crop of 45-85 % of each side at a
/// random place, rotated by up to ±12° about its centre, mirrored with probability
/// 1/2, gain 0.7-1.3, bias ±25 grey levels and gamma 0.8-1.25.
[[nodiscard]] DistractorView distractorView(const std::vector<cv::Mat>& sources, std::uint64_t seed,
                                            std::size_t index);

/// The image files (.png, .jpg, .jpeg, .ppm, .pgm, .bmp, .tif, .tiff) under each of
/// `roots` (folders are searched recursively; files are taken as given), sorted.
/// Throws Error(BadInput) naming a root that does not exist.
[[nodiscard]] std::vector<std::filesystem::path> imageFilesUnder(
    const std::vector<std::filesystem::path>& roots);

}  // namespace srs
