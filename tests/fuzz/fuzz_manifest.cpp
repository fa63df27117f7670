// libFuzzer target: the recognition and depth manifest readers. Relative frame
// paths resolve in a scratch folder holding a.png and b.png, so that entries
// naming real files get past the existence checks.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "fuzz_support.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/manifest.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const cv::Mat frame(40, 40, CV_8UC3, cv::Scalar(10, 120, 200));
    cv::imwrite((srs::fuzz::scratch() / "a.png").string(), frame);
    cv::imwrite((srs::fuzz::scratch() / "b.png").string(), frame);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = srs::fuzz::asText(data, size);
    const auto file = srs::fuzz::scratch() / "manifest.json";
    try {
        (void)srs::recognitionManifestFromJson(text, file);
    } catch (const srs::Error&) {
    }
    try {
        (void)srs::depthManifestFromJson(text, file);
    } catch (const srs::Error&) {
    }
    return 0;
}
