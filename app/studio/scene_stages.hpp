#pragma once
// Every stage of a scene's encoding as pictures for the inspector: the
// frames, composite features, pyramid levels, difference maps, conspicuity
// maps with their entropy weights, S_m, D_prox, D̂_prox, S_dm, the ROI steps,
// L_m in false colour, SURF and salient-SURF keypoints per channel, the f1→f2
// flow arrows and the depth layers after AHC.
#include <QImage>
#include <QString>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "srs/scene/explanation.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs::studio {

struct StagePicture {
    QString group;    ///< "Frames", "Saliency", "ROIs", "Keypoints", "Depth", ...
    QString title;    ///< e.g. "C^int conspicuity"
    QString caption;  ///< e.g. "H(C^int) = 5.21 bits (weight in eq 4.4)"
    QImage image;
    cv::Mat values;  ///< what the cursor reads (one channel), or empty
    QString valueName;
    int colourMap = -1;  ///< legend: cv::COLORMAP_* (-1: no legend)
    double minimum = 0, maximum = 1;
};

/// The title of the stage picture that shows a test-encoding finding's evidence (the
/// salient keypoints of its channel, that channel's whole-frame SURF for an empty one,
/// the pass-(a) flows for reversed frames, D̂_prox for depth, S_dm otherwise); empty for
/// findings of other stages.
[[nodiscard]] QString stageTitleFor(const Finding& finding);

/// The pictures of one encoding (built off the GUI thread: plain data).
[[nodiscard]] std::vector<StagePicture> stagePictures(const SceneCapture& capture,
                                                      const SceneEncoding& encoding);

/// A scene encoded from its frames for the Inspector, with every stage's picture: the
/// Inspector's background work (call it from a worker).
struct SceneInspection {
    QString scene;
    QString error;  ///< the frames could not be read or encoded
    std::vector<StagePicture> pictures;
    std::vector<std::string> warnings;
    double milliseconds = 0;
};
[[nodiscard]] SceneInspection inspectScene(const std::vector<std::string>& frames,
                                           const QString& scene, const Parameters& parameters);

}  // namespace srs::studio
