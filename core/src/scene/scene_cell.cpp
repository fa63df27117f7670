#include "srs/scene/scene_cell.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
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
        if (!descriptors.empty())
            std::memcpy(row + 7, descriptors.ptr<float>(r), 64 * sizeof(float));
    }
    return m;
}

std::size_t SceneCell::keypointCount(const ChannelMask& mask) const {
    std::size_t n = 0;
    for (std::size_t c = 0; c < 3; ++c)
        if (mask[c])
            n += channels[c].size();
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
        s.laplacian = k.laplacian;  // NOLINT(bugprone-signed-char-misuse): the sign is the value
        out.channels[c].keypoints.push_back(s);
    }
    return out;
}

bool identicalKeypoints(const std::vector<SceneKeypoint>& a, const std::vector<SceneKeypoint>& b) {
    if (a.size() != b.size())
        return false;
    const auto bits = [](float v) { return std::bit_cast<std::uint32_t>(v); };
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto& p = a[i];
        const auto& q = b[i];
        if (bits(p.x) != bits(q.x) || bits(p.y) != bits(q.y) || bits(p.dProx) != bits(q.dProx) ||
            bits(p.scale) != bits(q.scale) || bits(p.strength) != bits(q.strength) ||
            bits(p.orientation) != bits(q.orientation) || p.laplacian != q.laplacian)
            return false;
    }
    return true;
}

void roundDescriptors(cv::Mat& descriptors, DescriptorStorage storage) {
    if (descriptors.empty() || storage == DescriptorStorage::Float32)
        return;
    if (storage == DescriptorStorage::Float16) {
        cv::Mat half;
        descriptors.convertTo(half, CV_16F);
        half.convertTo(descriptors, CV_32F);
        return;
    }
    for (int r = 0; r < descriptors.rows; ++r) {
        auto* x = descriptors.ptr<float>(r);
        for (int d = 0; d < descriptors.cols; ++d)
            // + 0: -0 becomes +0, as the int8 0 the file keeps reads back
            x[d] = std::clamp(std::nearbyint(x[d] * 127.0f), -127.0f, 127.0f) / 127.0f + 0.0f;
    }
}

bool identical(const SceneCell& a, const SceneCell& b) {
    if (a.hasDepth != b.hasDepth || a.greyscale != b.greyscale || a.frameSize != b.frameSize ||
        a.workingSize != b.workingSize || a.motion != b.motion ||
        a.descriptorStorage != b.descriptorStorage || a.parametersHash != b.parametersHash ||
        a.parametersJson != b.parametersJson || a.warnings != b.warnings)
        return false;
    for (std::size_t c = 0; c < 3; ++c) {
        const auto& x = a.channels[c];
        const auto& y = b.channels[c];
        if (!identicalKeypoints(x.keypoints, y.keypoints))
            return false;
        if (x.descriptors.rows != y.descriptors.rows)
            return false;
        if (x.descriptors.rows > 0 &&
            (x.descriptors.cols != y.descriptors.cols ||
             std::memcmp(x.descriptors.data, y.descriptors.data,
                         x.descriptors.total() * x.descriptors.elemSize()) != 0))
            return false;
    }
    return true;
}

}  // namespace srs
