#include "srs/scene/scene_cell.hpp"

#include <cstring>

namespace srs {

cv::Mat SceneMatrix::asMatrix() const {
    cv::Mat m(static_cast<int>(keypoints.size()), 71, CV_32F, cv::Scalar(0));
    for (int r = 0; r < m.rows; ++r) {
        const auto& k = keypoints[static_cast<std::size_t>(r)];
        float* row = m.ptr<float>(r);
        row[0] = k.x;
        row[1] = k.y;
        row[2] = k.dProx;
        row[3] = k.scale;
        row[4] = k.strength;
        row[5] = k.orientation;
        row[6] = k.laplacian;
        if (!descriptors.empty()) std::memcpy(row + 7, descriptors.ptr<float>(r), 64 * sizeof(float));
    }
    return m;
}

std::size_t SceneCell::keypointCount(const ChannelMask& mask) const {
    std::size_t n = 0;
    for (std::size_t c = 0; c < 3; ++c)
        if (mask[c]) n += channels[c].size();
    return n;
}

ChannelKeypoints channelKeypointsOf(const SceneCell& cell, Channel channel) {
    const auto c = static_cast<std::size_t>(channel);
    ChannelKeypoints out;
    out.greyscale = cell.greyscale;
    out.computed[c] = true;
    for (const auto& k : cell.channels[c].keypoints) {
        SurfKeypoint s;
        s.x = k.x;
        s.y = k.y;
        s.scale = k.scale;
        s.response = k.strength;
        s.orientation = k.orientation;
        s.laplacian = k.laplacian;
        out.channels[c].keypoints.push_back(s);
    }
    return out;
}

bool identical(const SceneCell& a, const SceneCell& b) {
    if (a.hasDepth != b.hasDepth || a.greyscale != b.greyscale || a.frameSize != b.frameSize ||
        a.parametersHash != b.parametersHash || a.parametersJson != b.parametersJson ||
        a.warnings != b.warnings)
        return false;
    for (std::size_t c = 0; c < 3; ++c) {
        const auto& x = a.channels[c];
        const auto& y = b.channels[c];
        if (x.keypoints != y.keypoints) return false;
        if (x.descriptors.rows != y.descriptors.rows) return false;
        if (x.descriptors.rows > 0 &&
            (x.descriptors.cols != y.descriptors.cols ||
             std::memcmp(x.descriptors.data, y.descriptors.data,
                         x.descriptors.total() * x.descriptors.elemSize()) != 0))
            return false;
    }
    return true;
}

}  // namespace srs
