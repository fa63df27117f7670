#pragma once
// A reference scene for the database's tests: `keypoints` random keypoints and
// descriptors (float32) in each of H, S and V of a 640x480 frame, drawn from `seed`, so
// that the same call makes the same scene, cell bytes and all; frames, a PNG-looking
// thumbnail, the tag "indoor" and empty parameters, none of them read.
#include <cstdint>
#include <random>
#include <string>

#include "srs/database/reference_database.hpp"

namespace srs::testing {

inline NewScene randomScene(const std::string& name, int keypoints, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    NewScene s;
    s.name = name;
    s.framePaths = {"/data/" + name + "_f1.png", "/data/" + name + "_f2.png"};
    s.thumbnailPng = {0x89, 'P', 'N', 'G'};
    s.tags = {"indoor"};
    s.parametersJson = "{}";
    s.cell.frameSize = {640, 480};
    s.cell.parametersHash = 42;
    for (auto& m : s.cell.channels) {
        m.descriptors.create(keypoints, 64, CV_32F);
        for (int i = 0; i < keypoints; ++i) {
            m.keypoints.push_back({u(rng) * 640, u(rng) * 480, u(rng), 2, 100, 0, 1});
            for (int d = 0; d < 64; ++d)
                m.descriptors.at<float>(i, d) = u(rng);
        }
    }
    return s;
}

}  // namespace srs::testing
