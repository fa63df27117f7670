#include "srs/image/image_io.hpp"

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"

namespace srs {

namespace {
bool channelsEqual(const cv::Mat& bgr) {
    std::vector<cv::Mat> planes;
    cv::split(bgr, planes);
    return cv::countNonZero(planes[0] != planes[1]) == 0 &&
           cv::countNonZero(planes[1] != planes[2]) == 0;
}
}  // namespace

LoadedImage readImage(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(ErrorKind::Io, path.string() + ": no such file");
    if (std::filesystem::is_directory(path, ec))
        throw Error(ErrorKind::Io, path.string() + ": is a directory, not an image");
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe) throw Error(ErrorKind::Io, path.string() + ": cannot be opened for reading");
    }
    cv::Mat raw;
    try {
        raw = cv::imread(path.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception& e) {
        throw Error(ErrorKind::Corrupt, path.string() + ": not a readable image (" + e.what() + ")");
    }
    if (raw.empty())
        throw Error(ErrorKind::Corrupt,
                    path.string() + ": not a readable image (unknown format or damaged data)");
    // Apply EXIF orientation: IMREAD_COLOR does it, ANYCOLOR does not, so re-read colour files.
    if (raw.depth() == CV_16U) raw.convertTo(raw, CV_8U, 1.0 / 257.0);
    if (raw.depth() != CV_8U) raw.convertTo(raw, CV_8U);
    LoadedImage out;
    out.path = path;
    if (raw.channels() == 1) {
        cv::cvtColor(raw, out.bgr, cv::COLOR_GRAY2BGR);
        out.greyscale = true;
    } else if (raw.channels() == 4) {
        cv::cvtColor(raw, out.bgr, cv::COLOR_BGRA2BGR);
    } else {
        cv::Mat oriented = cv::imread(path.string(), cv::IMREAD_COLOR);
        out.bgr = oriented.empty() ? raw : oriented;
    }
    if (!out.greyscale) out.greyscale = channelsEqual(out.bgr);
    return out;
}

void writeImage(const std::filesystem::path& path, const cv::Mat& image) {
    bool ok = false;
    try {
        ok = cv::imwrite(path.string(), image);
    } catch (const cv::Exception& e) {
        throw Error(ErrorKind::Io, path.string() + ": cannot write image (" + e.what() + ")");
    }
    if (!ok) throw Error(ErrorKind::Io, path.string() + ": cannot write image");
}

}  // namespace srs
