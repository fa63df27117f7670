#pragma once
// Distractor scenes for the scale experiments (issue 18, docs/scale.md): real
// photos, each distractor a different random view of one of them (a crop,
// rotation, mirror and change of light), encoded by the full encoder as a
// single-frame scene. Distractor i depends only on (the source list, seed, i).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "srs/image/image_io.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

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

/// The readable images of imageFilesUnder(roots), to take distractor views of.
struct DistractorSources {
    std::vector<cv::Mat> images;               ///< BGR
    std::vector<std::filesystem::path> files;  ///< the file of images[i]
    std::vector<std::string> skipped;          ///< a sentence naming each unreadable file
};
/// Throws Error(BadInput) when no image under `roots` can be read.
[[nodiscard]] DistractorSources readDistractorSources(
    const std::vector<std::filesystem::path>& roots, const ImageLimits& limits);

/// Distractor `index` of `seed`, encoded with `parameters` (as given: the caller
/// chooses the threads) as a single-frame scene.
struct EncodedDistractor {
    ReferenceScene reference;  ///< named distractor-SEED-i, place distractor:<source stem>
    SceneCapture capture;      ///< f1: the view
    std::size_t source = 0;    ///< index into the sources
    std::string notes;         ///< "distractor i of seed S: <file>, <the view's recipe>"
};
[[nodiscard]] EncodedDistractor encodeDistractor(const DistractorSources& sources,
                                                 std::uint64_t seed, std::size_t index,
                                                 const Parameters& parameters);

/// Distractors 0 .. count-1 of `seed`, encoded with `parameters` as single-frame
/// references in memory (for srs evaluate --distractors N): named
/// distractor-SEED-i with the place distractor:<source stem>, the same names and
/// cells as srs db add-distractors gives. One scene per worker; `progress(done,
/// count)` after each.
[[nodiscard]] std::vector<ReferenceScene> encodeDistractorReferences(
    const DistractorSources& sources, std::uint64_t seed, std::size_t count,
    const Parameters& parameters, int threads,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The name and the place of distractor `index` of `seed` from `sourceFile`.
[[nodiscard]] std::string distractorName(std::uint64_t seed, std::size_t index);
[[nodiscard]] std::string distractorPlace(const std::filesystem::path& sourceFile);

}  // namespace srs
