#pragma once
// The 3-D view's background work: a scene compared with its candidate as a query
// compares them (matching, RANSAC), kept as the verified correspondences the view
// draws between the two clouds. Plain data, made off the GUI thread.
#include <QString>
#include <array>
#include <vector>

#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/widgets/scene_cloud_view.hpp"

namespace srs::studio {

/// What the background comparison of a scene with its candidate gave.
struct Scene3dMatch {
    QString error;
    std::vector<srs::widgets::SceneCorrespondence> correspondences;
    std::array<int, 3> matchesPerChannel{};  ///< mutual-ratio matches before RANSAC
    double milliseconds = 0;
};

/// `scene` as the test against `candidate`; an error is in `error`.
[[nodiscard]] Scene3dMatch matchForCloud(const SceneCell& scene, const ReferenceScene& candidate,
                                         const Parameters& parameters);

}  // namespace srs::studio
