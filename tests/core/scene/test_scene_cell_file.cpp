// The .srsc file: exact round trip; every truncation and thousands of random
// byte flips of a valid file give a clear error, never a crash or a silent change.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>

#include "srs/error.hpp"
#include "srs/scene/scene_cell_file.hpp"

namespace {

srs::SceneCell sampleCell(std::uint64_t seed, int perChannel) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    srs::SceneCell cell;
    cell.frameSize = {640, 480};
    cell.parametersHash = 0x0123456789abcdefULL;
    cell.parametersJson = R"({"decision": {"d_min": 0.01}})";
    cell.warnings = {"vertical motion dominates"};
    for (int c = 0; c < 3; ++c) {
        auto& m = cell.channels[static_cast<std::size_t>(c)];
        const int n = perChannel + c;
        m.descriptors.create(n, 64, CV_32F);
        for (int i = 0; i < n; ++i) {
            m.keypoints.push_back({u(rng) * 640, u(rng) * 480, u(rng), 1.2f + u(rng) * 10,
                                   u(rng) * 1e4f, u(rng) * 6.28f,
                                   static_cast<std::int8_t>(i % 2 ? 1 : -1)});
            for (int d = 0; d < 64; ++d)
                m.descriptors.at<float>(i, d) = u(rng) - 0.5f;
        }
    }
    return cell;
}

std::string errorOf(std::string_view bytes) {
    try {
        (void)srs::deserialiseSceneCell(bytes, "scene.srsc");
    } catch (const srs::Error& e) {
        EXPECT_EQ(e.kind(), srs::ErrorKind::Corrupt);
        return e.what();
    }
    return {};
}

}  // namespace

TEST(SceneCellFile, RoundTripIsExact) {
    const auto cell = sampleCell(1, 17);
    const auto again = srs::deserialiseSceneCell(srs::serialiseSceneCell(cell), "memory");
    EXPECT_TRUE(srs::identical(cell, again));
    EXPECT_EQ(again.keypointCount(), 17u + 18u + 19u);
    EXPECT_EQ(again.keypointCount({false, false, true}), 19u);
    // and through a file
    const auto path = std::filesystem::temp_directory_path() / "srs_test_roundtrip.srsc";
    srs::writeSceneCell(path, cell);
    EXPECT_TRUE(srs::identical(cell, srs::readSceneCell(path)));
    std::filesystem::remove(path);
}

TEST(SceneCellFile, UnknownDepthRoundTrips) {
    auto cell = sampleCell(3, 5);
    cell.channels[1].keypoints[2].dProx = std::numeric_limits<float>::quiet_NaN();
    const auto again = srs::deserialiseSceneCell(srs::serialiseSceneCell(cell), "memory");
    EXPECT_TRUE(std::isnan(again.channels[1].keypoints[2].dProx));
    EXPECT_TRUE(srs::identical(cell, again));  // NaN equals itself bit for bit
    auto other = cell;
    other.channels[1].keypoints[2].dProx = 0.5f;
    EXPECT_FALSE(srs::identical(cell, other));
}

TEST(SceneCellFile, EmptyChannelsAndNoDepth) {
    srs::SceneCell cell;
    cell.hasDepth = false;
    cell.greyscale = true;
    cell.frameSize = {160, 120};
    const auto again = srs::deserialiseSceneCell(srs::serialiseSceneCell(cell), "memory");
    EXPECT_TRUE(srs::identical(cell, again));
    EXPECT_FALSE(again.hasDepth);
    EXPECT_TRUE(again.greyscale);
    EXPECT_EQ(again.keypointCount(), 0u);
}

TEST(SceneCellFile, AsMatrixHas71Columns) {
    const auto cell = sampleCell(2, 3);
    const cv::Mat m = cell.channels[0].asMatrix();
    EXPECT_EQ(m.rows, 3);
    EXPECT_EQ(m.cols, 71);  // def 5.9: 7 localisation + 64 descriptor columns
    EXPECT_FLOAT_EQ(m.at<float>(1, 0), cell.channels[0].keypoints[1].x);
    EXPECT_FLOAT_EQ(m.at<float>(1, 7 + 5), cell.channels[0].descriptors.at<float>(1, 5));
}

TEST(SceneCellFile, EveryTruncationIsAnError) {
    const std::string bytes = srs::serialiseSceneCell(sampleCell(3, 4));
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        const auto e = errorOf(std::string_view(bytes).substr(0, n));
        ASSERT_FALSE(e.empty()) << "truncation to " << n << " bytes was accepted";
        ASSERT_NE(e.find("scene.srsc"), std::string::npos);
    }
}

TEST(SceneCellFile, RandomByteFlipsAreDetected) {
    const std::string bytes = srs::serialiseSceneCell(sampleCell(4, 5));
    std::mt19937_64 rng(99);
    for (int trial = 0; trial < 4000; ++trial) {
        std::string damaged = bytes;
        const std::size_t pos = rng() % damaged.size();
        const auto flip = static_cast<char>(1 + rng() % 255);  // never 0: the byte changes
        damaged[pos] = static_cast<char>(damaged[pos] ^ flip);
        ASSERT_FALSE(errorOf(damaged).empty()) << "flip at " << pos << " was not detected";
    }
}

TEST(SceneCellFile, ForeignAndNewerFilesSayWhatTheyAre) {
    EXPECT_NE(errorOf("\x89PNG\r\n\x1a\n0000000000000000").find("bad magic"), std::string::npos);
    std::string bytes = srs::serialiseSceneCell(sampleCell(5, 1));
    bytes[8] = 7;  // version 7
    EXPECT_NE(errorOf(bytes).find("format version 7"), std::string::npos);
    bytes = srs::serialiseSceneCell(sampleCell(5, 1));
    bytes[bytes.size() / 2] ^= 0x10;
    EXPECT_NE(errorOf(bytes).find("checksum"), std::string::npos);
    EXPECT_THROW((void)srs::readSceneCell("/nonexistent/x.srsc"), srs::Error);
}

// Issue 19: -o FILE never replaces what is not a regular file, writes through a
// symlink to its target, and keeps hard links linked.
TEST(SceneCellFile, WritingRefusesSpecialFilesFollowsSymlinksKeepsHardLinks) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "srs_test_write_targets";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto cell = sampleCell(3, 5);
    // a FIFO (mkfifo; a device node behaves the same) and a folder: refused by name, left alone
    const fs::path fifo = dir / "pipe";
    ASSERT_EQ(std::system(("mkfifo '" + fifo.string() + "'").c_str()), 0);
    try {
        srs::writeSceneCell(fifo, cell);
        ADD_FAILURE() << "a FIFO was written";
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("pipe: not a regular file (a FIFO)"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
    EXPECT_THROW(srs::writeSceneCell(dir, cell), srs::Error);
    EXPECT_TRUE(fs::is_directory(dir));
    // /dev/null as root would otherwise be replaced by a regular file
    EXPECT_THROW(srs::writeSceneCell("/dev/null", cell), srs::Error);
    EXPECT_TRUE(fs::is_character_file(fs::status("/dev/null")));
    // a symlink: the link stays, its target gets the cell
    const fs::path real = dir / "real.srsc", link = dir / "link.srsc";
    srs::writeSceneCell(real, sampleCell(4, 2));
    fs::create_symlink(real, link);
    srs::writeSceneCell(link, cell);
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_TRUE(srs::identical(srs::readSceneCell(real), cell));
    // a hard link: both names see the new cell
    const fs::path other = dir / "other.srsc";
    fs::create_hard_link(real, other);
    const auto next = sampleCell(5, 3);
    srs::writeSceneCell(other, next);
    EXPECT_EQ(fs::hard_link_count(real), 2u);
    EXPECT_TRUE(srs::identical(srs::readSceneCell(real), next));
    fs::remove_all(dir);
}

// Issue 18: compact descriptors. The rounding is IEEE half / round(x · 127), the
// cell holds the rounded values, the file keeps them exactly, and the bytes per
// keypoint are 25 + 64 × (4, 2, 1).
TEST(SceneCellFile, CompactDescriptorsRoundTripExactlyAndTakeTheirBytes) {
    cv::Mat d(1, 64, CV_32F, cv::Scalar(0));
    d.at<float>(0, 0) = 0.1f;
    d.at<float>(0, 1) = -0.5f;
    d.at<float>(0, 2) = 1.5f;  // beyond ±1: int8 clamps
    cv::Mat half = d.clone();
    srs::roundDescriptors(half, srs::DescriptorStorage::Float16);
    EXPECT_EQ(half.at<float>(0, 0), 0.0999755859375f);  // 0x2E66: 1638 / 16384
    EXPECT_EQ(half.at<float>(0, 1), -0.5f);
    EXPECT_EQ(half.at<float>(0, 2), 1.5f);
    cv::Mat small = d.clone();
    srs::roundDescriptors(small, srs::DescriptorStorage::Int8);
    EXPECT_EQ(small.at<float>(0, 0), 13.0f / 127.0f);   // 12.7 -> 13
    EXPECT_EQ(small.at<float>(0, 1), -64.0f / 127.0f);  // -63.5 -> -64 (to even)
    EXPECT_EQ(small.at<float>(0, 2), 1.0f);             // clamped to 127

    std::size_t previous = 0;
    for (const auto storage : {srs::DescriptorStorage::Float32, srs::DescriptorStorage::Float16,
                               srs::DescriptorStorage::Int8}) {
        auto cell = sampleCell(3, 40);
        cell.descriptorStorage = storage;
        for (auto& m : cell.channels)
            srs::roundDescriptors(m.descriptors, storage);
        const std::string bytes = srs::serialiseSceneCell(cell);
        EXPECT_TRUE(srs::identical(cell, srs::deserialiseSceneCell(bytes, "memory")))
            << static_cast<int>(storage);
        if (previous > 0) {
            const std::size_t perValue = storage == srs::DescriptorStorage::Float16 ? 2 : 1;
            const std::size_t saved = (storage == srs::DescriptorStorage::Float16 ? 4 - 2 : 2 - 1);
            EXPECT_EQ(previous - bytes.size(), cell.keypointCount() * 64 * saved) << perValue;
        }
        previous = bytes.size();
    }
    // a file of format 2 (no storage byte) is still read, as float32
    auto cell = sampleCell(4, 3);
    std::string v3 = srs::serialiseSceneCell(cell);
    const std::size_t storageAt = 8 + 4 + 8 + 4 + cell.parametersJson.size() + 1 + 4 * 4 + 1;
    ASSERT_EQ(v3[storageAt], 0);
    std::string v2 = v3.substr(0, storageAt) + v3.substr(storageAt + 1, v3.size() - storageAt - 9);
    v2[8] = 2;
    // re-checksum (FNV-1a 64 of the body)
    std::uint64_t h = 14695981039346656037ULL;
    for (unsigned char c : v2) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    v2.append(reinterpret_cast<const char*>(&h), 8);
    EXPECT_TRUE(srs::identical(cell, srs::deserialiseSceneCell(v2, "v2.srsc")));
}
