#include "scene3d_match.hpp"

#include <QElapsedTimer>

namespace srs::studio {

Scene3dMatch matchForCloud(const SceneCell& scene, const ReferenceScene& candidate,
                           const Parameters& parameters) {
    Scene3dMatch out;
    try {
        QElapsedTimer clock;
        clock.start();
        const SceneComparison comparison =
            compareScenes(scene, candidate, parameters, Variant{}, 0);
        out.correspondences = srs::widgets::verifiedCorrespondences(comparison);
        for (std::size_t c = 0; c < 3; ++c)
            out.matchesPerChannel[c] = int(comparison.matches[c].matches.size());
        out.milliseconds = double(clock.nsecsElapsed()) / 1e6;
    } catch (const std::exception& e) {
        out.error = QString::fromStdString(e.what());
    }
    return out;
}

}  // namespace srs::studio
