#pragma once
// The Matching matrix Ṁ_kp (def 6.11): the localisation of matched keypoints
// of two scenes, all colour channels pooled (eq 6.2).
#include <vector>

#include "srs/variant.hpp"

namespace srs {

/// One row of Ṁ_kp: [x1 y1 d1prox x2 y2 d2prox]. Scene 1 is the test scene.
/// The channel is kept for inspection only; the decision pools the channels.
struct MatchedKeypointPair {
    double x1 = 0, y1 = 0, d1 = 0;
    double x2 = 0, y2 = 0, d2 = 0;
    Channel channel = Channel::V;
};

struct MatchingMatrix {
    std::vector<MatchedKeypointPair> rows;
};

}  // namespace srs
