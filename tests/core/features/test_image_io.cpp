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

std::string le32(unsigned v) {
    return {static_cast<char>(v), static_cast<char>(v >> 8), static_cast<char>(v >> 16),
            static_cast<char>(v >> 24)};
}

// Only PNG, JPEG, BMP, PNM, TIFF and WebP reach OpenCV's decoders, told by their first
// bytes. fuzz_image found a 154-byte file that OpenCV's DICOM decoder (GDCM) read as a
// 2.9 GB element; it is refused by name now, as is any other format (PFM here, which
// OpenCV itself writes and reads). The six formats are read as before.
TEST(ImageIo, OnlyTheFormatsSrsReadsReachADecoder) {
    Dir d;
    std::string dicom(154, '\0');
    dicom.replace(0, 3, ":BM");
    dicom.replace(128, 4, "DICM");
    writeBytes(d.path / "fuzzed", dicom);
    srs::ErrorKind kind{};
    EXPECT_NE(errorOf(d.path / "fuzzed", &kind).find("fuzzed: not an image srs reads"),
              std::string::npos);
    EXPECT_EQ(kind, srs::ErrorKind::Corrupt);
    cv::Mat m(37, 53, CV_8UC3);
    cv::randu(m, 0, 255);
    if (cv::imwrite((d.path / "a.pfm").string(), m) &&
        !cv::imread((d.path / "a.pfm").string()).empty()) {
        EXPECT_NE(errorOf(d.path / "a.pfm").find("a.pfm: not an image srs reads"),
                  std::string::npos);
    }
    for (const char* name : {"a.png", "a.jpg", "a.bmp", "a.ppm", "a.tiff", "a.webp"}) {
        const fs::path file = d.path / name;
        if (!cv::imwrite(file.string(), m))
            continue;  // no writer for it in this OpenCV
        EXPECT_EQ(srs::imageHeaderSize(file), cv::Size(53, 37)) << name;
        EXPECT_EQ(srs::readImage(file).bgr.size(), m.size()) << name;
    }
}

// The header's size is checked before decoding in BMP, PNM, TIFF and WebP too: headers
// that claim 30000 x 30000 (900 megapixels) are refused by name, as PNG and JPEG are.
TEST(ImageIo, HeaderBombsOfEveryFormatAreRefused) {
    Dir d;
    const std::string side = le32(30000);
    std::string bmp = "BM" + le32(0) + le32(0) + le32(54) + le32(40) + side + side;
    bmp += std::string("\x01\x00\x18\x00", 4) + std::string(24, '\0');
    const std::string pnm = "P6\n# a comment\n30000 30000\n255\n" + std::string(64, '\x7f');
    std::string tiff = std::string("II*\0", 4) + le32(8) + std::string("\x02\x00", 2);
    for (const unsigned tag : {256u, 257u})  // ImageWidth, ImageLength: LONG, 1 value
        tiff +=
            std::string{static_cast<char>(tag), static_cast<char>(tag >> 8), 4, 0} + le32(1) + side;
    tiff += le32(0);
    const unsigned minusOne = 30000 - 1;  // VP8X stores width - 1 and height - 1 in 24 bits
    const std::string three{static_cast<char>(minusOne), static_cast<char>(minusOne >> 8),
                            static_cast<char>(minusOne >> 16)};
    const std::string webp =
        "RIFF" + le32(22) + "WEBP" + "VP8X" + le32(10) + std::string(4, '\0') + three + three;
    for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
             {"bomb.bmp", bmp}, {"bomb.ppm", pnm}, {"bomb.tiff", tiff}, {"bomb.webp", webp}}) {
        writeBytes(d.path / name, bytes);
        EXPECT_EQ(srs::imageHeaderSize(d.path / name), cv::Size(30000, 30000)) << name;
        srs::ErrorKind kind{};
        EXPECT_NE(errorOf(d.path / name, &kind)
                      .find(name + ": 30000x30000 is 900 megapixels, more than the 50"),
                  std::string::npos)
            << name;
        EXPECT_EQ(kind, srs::ErrorKind::BadInput) << name;
    }
}

}  // namespace
