#pragma once
// Reading frames from disk with errors that name the file and the problem.
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "srs/parameters/image_parameters.hpp"

namespace srs {

struct LoadedImage {
    cv::Mat bgr;             ///< CV_8UC3, EXIF orientation applied; a greyscale file is replicated
    bool greyscale = false;  ///< the file had one channel (or three equal channels)
    std::filesystem::path path;
    /// What was accepted with a warning (a damaged JPEG with image.damaged_jpeg = warn).
    std::vector<std::string> warnings;
};

/// What readImage accepts (docs/reliability.md); the defaults are ImageParameters'.
struct ImageLimits {
    std::int64_t maxPixels = 50'000'000;  ///< larger images are refused before decoding
    int minSide = 32;                     ///< frames narrower or lower than this are refused
    bool acceptDamagedJpeg = false;       ///< decode a damaged JPEG with a warning

    [[nodiscard]] static ImageLimits from(const ImageParameters& p);
};

/// The width and height a PNG or JPEG header claims, without decoding (0 x 0
/// for other formats or a header it cannot read).
[[nodiscard]] cv::Size imageHeaderSize(const std::filesystem::path& path);

/// Reads an image; throws Error(Io) when the file is missing, unreadable or not a
/// regular file (a FIFO, a device, a folder), Error(BadInput) when its header
/// claims more than limits.maxPixels or a side below limits.minSide, and
/// Error(Corrupt) when it is not a decodable image, a JPEG is truncated (no
/// end-of-image marker) or libjpeg finds its data corrupt (unless
/// limits.acceptDamagedJpeg: then a warning). 16-bit files are scaled to 8 bits, floating-point
/// ones in [0, 1] by 255.
[[nodiscard]] LoadedImage readImage(const std::filesystem::path& path,
                                    const ImageLimits& limits = {});

/// Writes an image (format from the extension); throws Error(Io) on failure.
void writeImage(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace srs
