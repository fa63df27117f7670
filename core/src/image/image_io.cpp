#include "srs/image/image_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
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

unsigned littleEndian(const std::vector<unsigned char>& b, std::size_t at, int bytes) {
    unsigned v = 0;
    for (int i = bytes - 1; i >= 0; --i)
        v = (v << 8) | b[at + static_cast<std::size_t>(i)];
    return v;
}

/// The formats readImage decodes, told by their first bytes. OpenCV's imread tries every
/// decoder it was built with (DICOM through GDCM, OpenEXR, Radiance HDR, Sun raster,
/// PFM, ...); a 154-byte file that GDCM takes for DICOM made it allocate 2.9 GB
/// (fuzz_image). Only these are handed to it.
enum class ImageFormat { Png, Jpeg, Bmp, Pnm, Tiff, Webp, Other };

ImageFormat formatOf(const std::vector<unsigned char>& b) {
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (b.size() >= 8 && std::equal(png, png + 8, b.begin()))
        return ImageFormat::Png;
    if (isJpeg(b))
        return ImageFormat::Jpeg;
    if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M')
        return ImageFormat::Bmp;
    if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6' && std::isspace(b[2]))
        return ImageFormat::Pnm;
    if (b.size() >= 8 && ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) ||
                          (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42)))
        return ImageFormat::Tiff;
    if (b.size() >= 16 && std::equal(b.begin(), b.begin() + 4, "RIFF") &&
        std::equal(b.begin() + 8, b.begin() + 12, "WEBP"))
        return ImageFormat::Webp;
    return ImageFormat::Other;
}

/// PNM: "P6 <width> <height> ..." with # comments between the fields.
cv::Size pnmSizeOf(const std::vector<unsigned char>& b) {
    std::size_t i = 2;
    std::array<long long, 2> field{0, 0};
    for (auto& f : field) {
        while (i < b.size() && (std::isspace(b[i]) || b[i] == '#')) {
            if (b[i] == '#')
                while (i < b.size() && b[i] != '\n')
                    ++i;
            else
                ++i;
        }
        if (i >= b.size() || !std::isdigit(b[i]))
            return {};
        for (; i < b.size() && std::isdigit(b[i]); ++i)
            f = std::min<long long>(f * 10 + (b[i] - '0'), 1 << 30);
    }
    return {static_cast<int>(field[0]), static_cast<int>(field[1])};
}

/// TIFF: ImageWidth (256) and ImageLength (257) of the first IFD, when it is in `b`.
cv::Size tiffSizeOf(const std::vector<unsigned char>& b) {
    const bool little = b[0] == 'I';
    const auto read = [&](std::size_t at, int bytes) {
        return little ? littleEndian(b, at, bytes) : bigEndian(b, at, bytes);
    };
    const std::size_t ifd = read(4, 4);
    if (ifd + 2 > b.size())
        return {};
    const unsigned entries = read(ifd, 2);
    cv::Size size;
    for (unsigned e = 0; e < entries && ifd + 2 + 12 * (e + 1) <= b.size(); ++e) {
        const std::size_t at = ifd + 2 + 12 * e;
        const unsigned tag = read(at, 2), type = read(at + 2, 2);
        const unsigned value = type == 3 ? read(at + 8, 2) : read(at + 8, 4);  // SHORT or LONG
        const int v = static_cast<int>(std::min<unsigned>(value, 1u << 30));
        if (tag == 256)
            size.width = v;
        else if (tag == 257)
            size.height = v;
    }
    return size;
}

/// WebP: the canvas of VP8X, or the frame of a lone VP8 or VP8L chunk.
cv::Size webpSizeOf(const std::vector<unsigned char>& b) {
    if (b.size() < 30)
        return {};
    const auto chunk = [&](const char* name) {
        return std::equal(b.begin() + 12, b.begin() + 16, name);
    };
    if (chunk("VP8X"))
        return {static_cast<int>(littleEndian(b, 24, 3) + 1),
                static_cast<int>(littleEndian(b, 27, 3) + 1)};
    if (chunk("VP8L")) {
        const unsigned bits = littleEndian(b, 21, 4);
        return {static_cast<int>((bits & 0x3FFF) + 1),
                static_cast<int>(((bits >> 14) & 0x3FFF) + 1)};
    }
    if (chunk("VP8 "))
        return {static_cast<int>(littleEndian(b, 26, 2) & 0x3FFF),
                static_cast<int>(littleEndian(b, 28, 2) & 0x3FFF)};
    return {};
}

/// The size the header of a PNG (IHDR), a JPEG (its first start-of-frame), a BMP, a PNM,
/// a TIFF (its first IFD) or a WebP in `b` (of that `format`, formatOf(b)) claims;
/// 0 x 0 otherwise.
cv::Size headerSizeOf(const std::vector<unsigned char>& b, ImageFormat format) {
    switch (format) {
        case ImageFormat::Png:
            if (b.size() >= 24 && b[12] == 'I' && b[13] == 'H' && b[14] == 'D' && b[15] == 'R')
                return {static_cast<int>(std::min<unsigned>(bigEndian(b, 16, 4), 1u << 30)),
                        static_cast<int>(std::min<unsigned>(bigEndian(b, 20, 4), 1u << 30))};
            return {};
        case ImageFormat::Bmp: {  // BITMAPINFOHEADER: signed width and height (negative: top-down)
            const auto side = [&](std::size_t at) {
                const auto v = static_cast<std::int32_t>(littleEndian(b, at, 4));
                return static_cast<int>(std::min<std::int64_t>(std::abs(std::int64_t{v}), 1 << 30));
            };
            return {side(18), side(22)};
        }
        case ImageFormat::Pnm:
            return pnmSizeOf(b);
        case ImageFormat::Tiff:
            return tiffSizeOf(b);
        case ImageFormat::Webp:
            return webpSizeOf(b);
        case ImageFormat::Jpeg:
            break;
        case ImageFormat::Other:
            return {};
    }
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
    requireRegularFile(path, "an image");
    const std::vector<unsigned char> head = readPrefix(path, kHeaderBytes);
    return headerSizeOf(head, formatOf(head));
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
    // Check the format and the size the header claims before decoding anything.
    const std::vector<unsigned char> head = readPrefix(path, kHeaderBytes);
    const ImageFormat format = formatOf(head);
    if (format == ImageFormat::Other)
        throw Error(ErrorKind::Corrupt,
                    path.string() +
                        ": not an image srs reads (PNG, JPEG, BMP, PNM, TIFF or WebP, told by "
                        "the file's first bytes; other formats are not handed to a decoder)");
    const cv::Size claimed = headerSizeOf(head, format);
    const std::int64_t pixels = static_cast<std::int64_t>(claimed.width) * claimed.height;
    if (pixels > limits.maxPixels)
        throw Error(ErrorKind::BadInput, path.string() + ": " + std::to_string(claimed.width) +
                                             "x" + std::to_string(claimed.height) + " is " +
                                             megapixels(pixels) + " megapixels, more than the " +
                                             megapixels(limits.maxPixels) +
                                             " this reads (image.max_megapixels); resize it first");
    std::vector<std::string> warnings;
    if (format == ImageFormat::Jpeg) {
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
