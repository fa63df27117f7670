#pragma once
// Seeded synthetic views of a scene: "the same place, seen again" for the
// decision calibration's same-place distribution when a database holds no two
// snapshots of a place (issue 15; docs/real_photos.md). One random homography
// (a crop zoomed back to the frame, a rotation, a perspective jitter) is applied
// to f1 and to f2 alike, so a sideways pair keeps its parallax order, then one
// change of light, blur and noise. View `index` of `seed` depends only on them
// and the frames: the same bits on every run.
#include <cstdint>
#include <string>

#include "srs/scene/scene_encoder.hpp"

namespace srs {

struct SyntheticView {
    SceneCapture capture;  ///< the frames' size, type and greyscale flag; no paths
    std::string recipe;    ///< the perturbation in words
};

/// The perturbations, each drawn uniformly:
/// - crop: 80-95 % of each side at a random place, zoomed back to the frame;
/// - rotation: ±6° about the crop's centre;
/// - homography: each corner moved by up to ±3 % of the side;
/// - contrast (gain 0.75-1.3), brightness (bias ±20 grey levels), gamma 0.8-1.25;
/// - Gaussian blur σ 0-1.2 px; Gaussian noise σ 0-4 grey levels.
[[nodiscard]] SyntheticView syntheticView(const SceneCapture& capture, std::uint64_t seed,
                                          std::size_t index);

}  // namespace srs
