// Issue 19: image reading checks before it decodes. Each bad input gets an
// srs::Error naming the file and the problem, never a hang, an OpenCV
// assertion or gigabytes of memory; good images are read as before.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "srs/error.hpp"
#include "srs/image/image_io.hpp"

namespace {

namespace fs = std::filesystem;

struct Dir {
    fs::path path = fs::temp_directory_path() / ("srs-image-io-" + std::to_string(::getpid()));
    Dir() {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Dir() { fs::remove_all(path); }
};

std::string errorOf(const fs::path& p, srs::ErrorKind* kind = nullptr) {
    try {
        (void)srs::readImage(p);
    } catch (const srs::Error& e) {
        if (kind)
            *kind = e.kind();
        return e.what();
    }
    return {};
}

void writeBytes(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

std::string be32(unsigned v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
            static_cast<char>(v)};
}

TEST(ImageIo, HeaderSizesAreReadWithoutDecoding) {
    Dir d;
    cv::Mat m(37, 53, CV_8UC3, cv::Scalar(10, 20, 30));
    cv::imwrite((d.path / "a.png").string(), m);
    cv::imwrite((d.path / "a.jpg").string(), m);
    EXPECT_EQ(srs::imageHeaderSize(d.path / "a.png"), cv::Size(53, 37));
    EXPECT_EQ(srs::imageHeaderSize(d.path / "a.jpg"), cv::Size(53, 37));
    const fs::path doc = fs::path(SRS_OPENCV_SAMPLES) / "aloeL.jpg";  // EXIF before the frame
    if (fs::exists(doc)) {
        EXPECT_EQ(srs::imageHeaderSize(doc), cv::Size(1282, 1110));
    }
}

TEST(ImageIo, BadInputIsNamedBeforeDecoding) {
    Dir d;
    srs::ErrorKind kind{};
    // a PNG whose header claims 32768 x 32768: refused from the header, at once
    const std::string ihdr =
        "IHDR" + be32(32768) + be32(32768) + std::string("\x08\x02\x00\x00\x00", 5);
    writeBytes(d.path / "bomb.png",
               std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(0));
    EXPECT_NE(
        errorOf(d.path / "bomb.png", &kind).find("bomb.png: 32768x32768 is 1073.74 megapixels"),
        std::string::npos);
    EXPECT_EQ(kind, srs::ErrorKind::BadInput);
    // a truncated JPEG (libjpeg would decode half a grey frame)
    cv::Mat m(200, 300, CV_8UC3);
    cv::randu(m, 0, 255);
    std::vector<unsigned char> jpeg;
    cv::imencode(".jpg", m, jpeg);
    writeBytes(d.path / "cut.jpg", std::string(jpeg.begin(), jpeg.begin() + jpeg.size() / 2));
    EXPECT_NE(errorOf(d.path / "cut.jpg", &kind).find("cut.jpg: a truncated JPEG"),
              std::string::npos);
    EXPECT_EQ(kind, srs::ErrorKind::Corrupt);
    writeBytes(d.path / "whole.jpg", std::string(jpeg.begin(), jpeg.end()));
    EXPECT_EQ(srs::readImage(d.path / "whole.jpg").bgr.size(), m.size());
    // a strip and a single pixel: below the pipeline's minimum
    cv::imwrite((d.path / "strip.png").string(), cv::Mat(5000, 1, CV_8UC1, cv::Scalar(128)));
    EXPECT_NE(errorOf(d.path / "strip.png").find("strip.png: 1x5000 is smaller than the 32x32"),
              std::string::npos);
    cv::imwrite((d.path / "dot.png").string(), cv::Mat(1, 1, CV_8UC3, cv::Scalar(1, 2, 3)));
    EXPECT_NE(errorOf(d.path / "dot.png").find("smaller than"), std::string::npos);
    // a FIFO would block forever; an empty path names itself
    ASSERT_EQ(std::system(("mkfifo '" + (d.path / "pipe.png").string() + "'").c_str()), 0);
    EXPECT_NE(errorOf(d.path / "pipe.png").find("pipe.png: not a regular file"), std::string::npos);
    EXPECT_EQ(errorOf(""), "an empty path is not an image");
}

TEST(ImageIo, FloatImagesInUnitRangeAreScaled) {
    Dir d;
    cv::Mat f(40, 40, CV_32FC1, cv::Scalar(0.5f));
    f(cv::Rect(0, 0, 20, 40)).setTo(1.0f);
    const fs::path p = d.path / "unit.tiff";
    if (!cv::imwrite(p.string(), f))
        GTEST_SKIP() << "no float TIFF writer";
    const auto img = srs::readImage(p);
    EXPECT_EQ(img.bgr.at<cv::Vec3b>(0, 0)[0], 255);   // 1.0 -> 255, not 1
    EXPECT_EQ(img.bgr.at<cv::Vec3b>(0, 39)[0], 128);  // 0.5 -> 127.5, rounded
}

// A JPEG whose entropy-coded data is damaged: libjpeg documents that a marker
// met inside the data ends the segment early ("premature end of data segment"),
// and cv::imread decodes the rest as grey with only a note on stderr. srs refuses
// it by default and, with image.damaged_jpeg = warn, reads it with a warning.
TEST(ImageIo, DamagedJpegDataIsRefusedOrWarned) {
    Dir d;
    cv::Mat noise(240, 320, CV_8UC3);
    cv::RNG rng(19);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    const fs::path good = d.path / "good.jpg";
    cv::imwrite(good.string(), noise);
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 4000u);
    EXPECT_NO_THROW((void)srs::readImage(good));

    std::string damaged = bytes;
    const std::size_t middle = damaged.size() / 2;  // inside the scan: headers are < 1 KB
    damaged[middle] = static_cast<char>(0xFF);
    damaged[middle + 1] = static_cast<char>(0xD3);  // RST3 where no restart interval is set
    const fs::path bad = d.path / "flipped.jpg";
    writeBytes(bad, damaged);
    srs::ErrorKind kind{};
    const std::string message = errorOf(bad, &kind);
    EXPECT_EQ(kind, srs::ErrorKind::Corrupt);
    EXPECT_NE(message.find("flipped.jpg: damaged JPEG data (libjpeg: Corrupt JPEG data"),
              std::string::npos)
        << message;

    srs::ImageParameters lenient;
    lenient.damagedJpeg = srs::DamagedJpeg::Warn;
    const auto read = srs::readImage(bad, srs::ImageLimits::from(lenient));
    EXPECT_EQ(read.bgr.size(), cv::Size(320, 240));
    ASSERT_EQ(read.warnings.size(), 1u);
    EXPECT_NE(read.warnings[0].find("flipped.jpg: damaged JPEG data"), std::string::npos);
}

// No false alarm: every JPEG of OpenCV's samples and of the shared data sets
// (when present) is whole, so none may be called damaged.
TEST(ImageIo, WholeJpegsAreNotCalledDamaged) {
    int checked = 0;
    for (const char* root : {SRS_OPENCV_SAMPLES, SRS_SHARED_DATA}) {
        if (!fs::exists(root))
            continue;
        for (const auto& entry : fs::recursive_directory_iterator(root)) {
            const auto ext = entry.path().extension().string();
            if (!entry.is_regular_file() || (ext != ".jpg" && ext != ".jpeg" && ext != ".JPG"))
                continue;
            if (srs::imageHeaderSize(entry.path()).area() == 0)
                continue;  // not a baseline/progressive JPEG header srs reads
            EXPECT_NO_THROW((void)srs::readImage(entry.path())) << entry.path();
            ++checked;
        }
    }
    if (checked == 0)
        GTEST_SKIP() << "no JPEG samples on this machine";
}

// image.max_megapixels and image.min_side are the caps readImage applies.
TEST(ImageIo, TheCapsAreParameters) {
    Dir d;
    cv::imwrite((d.path / "a.png").string(), cv::Mat(300, 400, CV_8UC3, cv::Scalar::all(90)));
    srs::ImageParameters p;
    p.maxMegapixels = 0.1;  // 400 x 300 = 0.12 MP
    try {
        (void)srs::readImage(d.path / "a.png", srs::ImageLimits::from(p));
        FAIL() << "a 0.12 MP image passed a 0.1 MP cap";
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("400x300 is 0.12 megapixels, more than the 0.10"),
                  std::string::npos)
            << e.what();
    }
    p.maxMegapixels = 0.2;
    p.minSide = 301;
    EXPECT_THROW((void)srs::readImage(d.path / "a.png", srs::ImageLimits::from(p)), srs::Error);
    p.minSide = 300;
    EXPECT_EQ(srs::readImage(d.path / "a.png", srs::ImageLimits::from(p)).bgr.cols, 400);
}

}  // namespace
