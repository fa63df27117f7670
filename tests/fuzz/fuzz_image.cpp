// libFuzzer target: image loading through srs's checks (readImage: the header
// cap, the JPEG end marker and libjpeg's verdict on the data, the minimum
// size), on the bytes written to a scratch file. The cap is lowered to
// 4 megapixels so that one input cannot take the fuzzer's memory.
#include "fuzz_support.hpp"
#include "srs/error.hpp"
#include "srs/image/image_io.hpp"
#include "srs/image/jpeg_integrity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = srs::fuzz::asText(data, size);
    (void)srs::checkJpegIntegrity(bytes);  // never throws, whatever the bytes
    srs::ImageLimits limits;
    limits.maxPixels = 4'000'000;
    const auto file = srs::fuzz::writeScratch("image", bytes);
    try {
        const srs::LoadedImage image = srs::readImage(file, limits);
        if (image.bgr.type() != CV_8UC3 || image.bgr.cols < limits.minSide ||
            image.bgr.rows < limits.minSide)
            std::abort();  // readImage's contract
    } catch (const srs::Error&) {
    }
    return 0;
}
