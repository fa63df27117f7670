#pragma once
// Reading frames from disk with errors that name the file and the problem.
#include <filesystem>
#include <opencv2/core.hpp>

namespace srs {

struct LoadedImage {
    cv::Mat bgr;             ///< CV_8UC3, EXIF orientation applied; a greyscale file is replicated
    bool greyscale = false;  ///< the file had one channel (or three equal channels)
    std::filesystem::path path;
};

/// Reads an image; throws Error(Io) when the file is missing or unreadable and
/// Error(Corrupt) when it is not a decodable image. 16-bit files are scaled to 8 bits.
[[nodiscard]] LoadedImage readImage(const std::filesystem::path& path);

/// Writes an image (format from the extension); throws Error(Io) on failure.
void writeImage(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace srs
