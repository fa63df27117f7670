#include "srs/image/image_io.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string_view>
#include <vector>

#include "srs/error.hpp"
#include "srs/file_system.hpp"
#include "srs/image/jpeg_integrity.hpp"

namespace srs {

namespace {

bool channelsEqual(const cv::Mat& bgr) {
    std::vector<cv::Mat> planes;
    cv::split(bgr, planes);
    return cv::countNonZero(planes[0] != planes[1]) == 0 &&
           cv::countNonZero(planes[1] != planes[2]) == 0;
}

std::vector<unsigned char> readPrefix(const std::filesystem::path& path, std::size_t n) {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes(n);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(n));
    bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
    return bytes;
}

unsigned bigEndian(const std::vector<unsigned char>& b, std::size_t at, int bytes) {
    unsigned v = 0;
    for (int i = 0; i < bytes; ++i)
        v = (v << 8) | b[at + static_cast<std::size_t>(i)];
    return v;
}

bool isJpeg(const std::vector<unsigned char>& b) {
    return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

/// The size a PNG IHDR or the first JPEG start-of-frame in `b` claims; 0 x 0 otherwise.
cv::Size headerSizeOf(const std::vector<unsigned char>& b) {
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (b.size() >= 24 && std::equal(png, png + 8, b.begin()) && b[12] == 'I' && b[13] == 'H' &&
        b[14] == 'D' && b[15] == 'R')
        return {static_cast<int>(std::min<unsigned>(bigEndian(b, 16, 4), 1u << 30)),
                static_cast<int>(std::min<unsigned>(bigEndian(b, 20, 4), 1u << 30))};
    if (!isJpeg(b))
        return {};
    // walk the JPEG segments to the first start-of-frame marker (SOF0-15 but DHT, JPG, DAC)
    std::size_t i = 2;
    while (i + 4 <= b.size()) {
        if (b[i] != 0xFF)
            return {};
        const unsigned marker = b[i + 1];
        if (marker == 0xFF) {
            ++i;
            continue;
        }
        if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
            i += 2;
            continue;
        }
        const unsigned length = bigEndian(b, i + 2, 2);
        if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
            marker != 0xCC) {
            if (i + 9 > b.size())
                return {};
            return {static_cast<int>(bigEndian(b, i + 7, 2)),
                    static_cast<int>(bigEndian(b, i + 5, 2))};
        }
        if (length < 2)
            return {};
        i += 2 + length;
    }
    return {};
}

constexpr std::size_t kHeaderBytes = 1 << 20;  ///< room for EXIF before a JPEG's frame header

std::string readWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof())
        throw Error(ErrorKind::Io, path.string() + ": cannot be read");
    return bytes;
}

/// "50", or "0.5" below one megapixel.
std::string megapixels(std::int64_t pixels) {
    if (pixels >= 1000000 && pixels % 1000000 == 0)
        return std::to_string(pixels / 1000000);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", static_cast<double>(pixels) / 1e6);
    return buffer;
}

}  // namespace

ImageLimits ImageLimits::from(const ImageParameters& p) {
    ImageLimits limits;
    limits.maxPixels = static_cast<std::int64_t>(p.maxMegapixels * 1e6);
    limits.minSide = p.minSide;
    limits.acceptDamagedJpeg = p.damagedJpeg == DamagedJpeg::Warn;
    return limits;
}

cv::Size imageHeaderSize(const std::filesystem::path& path) {
    return headerSizeOf(readPrefix(path, kHeaderBytes));
}

LoadedImage readImage(const std::filesystem::path& path, const ImageLimits& limits) {
    if (path.empty())
        throw Error(ErrorKind::Io, "an empty path is not an image");
    requireRegularFile(path, "an image");
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe)
            throw Error(ErrorKind::Io, path.string() + ": cannot be opened for reading");
    }
    // Check the size the header claims before decoding anything.
    const std::vector<unsigned char> head = readPrefix(path, kHeaderBytes);
    const cv::Size claimed = headerSizeOf(head);
    const std::int64_t pixels = static_cast<std::int64_t>(claimed.width) * claimed.height;
    if (pixels > limits.maxPixels)
        throw Error(ErrorKind::BadInput, path.string() + ": " + std::to_string(claimed.width) +
                                             "x" + std::to_string(claimed.height) + " is " +
                                             megapixels(pixels) + " megapixels, more than the " +
                                             megapixels(limits.maxPixels) +
                                             " this reads (image.max_megapixels); resize it first");
    std::vector<std::string> warnings;
    if (isJpeg(head)) {
        // One read of the file serves both JPEG checks.
        const std::string bytes = readWholeFile(path);
        if (bytes.size() >= 4) {
            // a truncated JPEG decodes to a half-grey frame with only a libjpeg note on stderr
            const std::string_view tail = std::string_view(bytes).substr(
                bytes.size() - std::min<std::size_t>(bytes.size(), 4096));
            if (tail.find("\xFF\xD9") == std::string_view::npos)
                throw Error(ErrorKind::Corrupt,
                            path.string() + ": a truncated JPEG (no end-of-image marker)");
        }
        const JpegIntegrity integrity = checkJpegIntegrity(bytes);
        if (integrity.damaged) {
            const std::string what =
                "libjpeg: " + integrity.message +
                (integrity.warnings > 1
                     ? " (and " + std::to_string(integrity.warnings - 1) + " more warnings)"
                     : std::string());
            if (!limits.acceptDamagedJpeg)
                throw Error(ErrorKind::Corrupt,
                            path.string() + ": damaged JPEG data (" + what +
                                "); image.damaged_jpeg = warn decodes it as far as it can");
            warnings.push_back(path.string() +
                               ": damaged JPEG data, decoded as far as libjpeg can (" + what + ")");
        }
    }
    cv::Mat raw;
    try {
        raw = cv::imread(path.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception& e) {
        throw Error(ErrorKind::Corrupt,
                    path.string() + ": not a readable image (" + e.what() + ")");
    }
    if (raw.empty())
        throw Error(ErrorKind::Corrupt,
                    path.string() + ": not a readable image (unknown format or damaged data)");
    if (raw.cols < limits.minSide || raw.rows < limits.minSide)
        throw Error(ErrorKind::BadInput, path.string() + ": " + std::to_string(raw.cols) + "x" +
                                             std::to_string(raw.rows) + " is smaller than the " +
                                             std::to_string(limits.minSide) + "x" +
                                             std::to_string(limits.minSide) +
                                             " pixels the pipeline needs (image.min_side)");
    if (raw.depth() == CV_16U)
        raw.convertTo(raw, CV_8U, 1.0 / 257.0);
    if (raw.depth() == CV_32F || raw.depth() == CV_64F) {
        double lo = 0, hi = 0;
        cv::minMaxLoc(raw.reshape(1), &lo, &hi);
        raw.convertTo(raw, CV_8U, hi <= 1.0 && lo >= 0.0 ? 255.0 : 1.0);  // [0, 1] images
    }
    if (raw.depth() != CV_8U)
        raw.convertTo(raw, CV_8U);
    LoadedImage out;
    out.path = path;
    out.warnings = std::move(warnings);
    if (raw.channels() == 1) {
        cv::cvtColor(raw, out.bgr, cv::COLOR_GRAY2BGR);
        out.greyscale = true;
    } else if (raw.channels() == 4) {
        cv::cvtColor(raw, out.bgr, cv::COLOR_BGRA2BGR);
    } else {
        // EXIF orientation: IMREAD_COLOR applies it, ANYCOLOR does not, so colour files are re-read
        cv::Mat oriented = cv::imread(path.string(), cv::IMREAD_COLOR);
        out.bgr = oriented.empty() ? raw : oriented;
    }
    if (!out.greyscale)
        out.greyscale = channelsEqual(out.bgr);
    return out;
}

void writeImage(const std::filesystem::path& path, const cv::Mat& image) {
    bool ok = false;
    try {
        ok = cv::imwrite(path.string(), image);
    } catch (const cv::Exception& e) {
        throw Error(ErrorKind::Io, path.string() + ": cannot write image (" + e.what() + ")");
    }
    if (!ok)
        throw Error(ErrorKind::Io, path.string() + ": cannot write image");
}

}  // namespace srs
