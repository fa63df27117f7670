#include "srs/database/distractors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>

#include <mutex>

#include "srs/error.hpp"
#include "srs/features/surf.hpp"
#include "srs/parallel_for.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/seed_mixing.hpp"

namespace srs {

DistractorView distractorView(const std::vector<cv::Mat>& sources, std::uint64_t seed,
                              std::size_t index) {
    if (sources.empty())
        throwBadInput("distractors: no source image");
    std::mt19937_64 rng(splitMix64(splitMix64(seed) ^ static_cast<std::uint64_t>(index)));
    const auto uniform = [&](double a, double b) {
        return std::uniform_real_distribution<double>(a, b)(rng);
    };
    DistractorView view;
    view.source = static_cast<std::size_t>(rng() % sources.size());
    const cv::Mat& src = sources[view.source];
    const int w = std::max(16, static_cast<int>(std::lround(src.cols * uniform(0.45, 0.85))));
    const int h = std::max(16, static_cast<int>(std::lround(src.rows * uniform(0.45, 0.85))));
    const int cw = std::min(w, src.cols), ch = std::min(h, src.rows);
    const int x0 = static_cast<int>(uniform(0, src.cols - cw + 1 - 1e-9));
    const int y0 = static_cast<int>(uniform(0, src.rows - ch + 1 - 1e-9));
    const double angle = uniform(-12, 12);
    const bool mirror = uniform(0, 1) < 0.5;
    const double gain = uniform(0.7, 1.3), bias = uniform(-25, 25), gamma = uniform(0.8, 1.25);
    // rotate the source about the crop's centre, then cut the crop
    const cv::Point2f centre(static_cast<float>(x0 + cw / 2.0), static_cast<float>(y0 + ch / 2.0));
    cv::Mat rotation = cv::getRotationMatrix2D(centre, angle, 1.0);
    rotation.at<double>(0, 2) -= x0;
    rotation.at<double>(1, 2) -= y0;
    cv::Mat crop;
    cv::warpAffine(src, crop, rotation, cv::Size(cw, ch), cv::INTER_LINEAR, cv::BORDER_REFLECT101);
    if (mirror)
        cv::flip(crop, crop, 1);
    cv::Mat lut(1, 256, CV_8U);
    for (int v = 0; v < 256; ++v)
        lut.at<unsigned char>(v) = cv::saturate_cast<unsigned char>(
            255.0 * std::pow(std::clamp((gain * v + bias) / 255.0, 0.0, 1.0), gamma));
    cv::LUT(crop, lut, view.image);
    char recipe[200];
    std::snprintf(recipe, sizeof recipe,
                  "crop %dx%d at (%d,%d), rotated %.1f deg%s, gain %.2f, bias %+.0f, gamma %.2f",
                  cw, ch, x0, y0, angle, mirror ? ", mirrored" : "", gain, bias, gamma);
    view.recipe = recipe;
    return view;
}

std::vector<std::filesystem::path> imageFilesUnder(
    const std::vector<std::filesystem::path>& roots) {
    static const std::set<std::string> kExtensions = {".png", ".jpg", ".jpeg", ".ppm",
                                                      ".pgm", ".bmp", ".tif",  ".tiff"};
    const auto isImage = [](const std::filesystem::path& p) {
        std::string e = p.extension().string();
        std::transform(e.begin(), e.end(), e.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return kExtensions.count(e) > 0;
    };
    std::vector<std::filesystem::path> out;
    for (const auto& root : roots) {
        std::error_code ec;
        if (std::filesystem::is_directory(root, ec)) {
            for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
                 !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
                if (it->is_regular_file(ec) && isImage(it->path()))
                    out.push_back(it->path());
        } else if (std::filesystem::is_regular_file(root, ec)) {
            out.push_back(root);
        } else {
            throwBadInput(root.string() + ": no such file or folder of images");
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

DistractorSources readDistractorSources(const std::vector<std::filesystem::path>& roots,
                                        const ImageLimits& limits) {
    DistractorSources sources;
    for (const auto& f : imageFilesUnder(roots)) {
        try {
            sources.images.push_back(readImage(f, limits).bgr);
            sources.files.push_back(f);
        } catch (const Error& e) {
            sources.skipped.push_back(std::string("skipped ") + e.what());
        }
    }
    if (sources.images.empty())
        throwBadInput("distractors: no readable image under the --from folders");
    return sources;
}

std::string distractorName(std::uint64_t seed, std::size_t index) {
    return "distractor-" + std::to_string(seed) + "-" + std::to_string(index);
}

std::string distractorPlace(const std::filesystem::path& sourceFile) {
    return "distractor:" + sourceFile.stem().string();
}

EncodedDistractor encodeDistractor(const DistractorSources& sources, std::uint64_t seed,
                                   std::size_t index, const Parameters& parameters) {
    DistractorView view = distractorView(sources.images, seed, index);
    EncodedDistractor d;
    d.capture.f1 = std::move(view.image);
    d.source = view.source;
    const std::filesystem::path& file = sources.files[view.source];
    d.reference = {distractorName(seed, index), distractorPlace(file),
                   encodeSceneCell(d.capture, parameters)};
    d.notes = "distractor " + std::to_string(index) + " of seed " + std::to_string(seed) + ": " +
              file.string() + ", " + view.recipe;
    return d;
}

std::vector<ReferenceScene> encodeDistractorReferences(
    const DistractorSources& sources, std::uint64_t seed, std::size_t count,
    const Parameters& parameters, int threads,
    const std::function<void(std::size_t, std::size_t)>& progress) {
    Parameters single = parameters;
    single.features.threads = 1;  // one scene per worker
    std::vector<ReferenceScene> out(count);
    std::size_t done = 0;
    std::mutex progressMutex;
    detail::parallelFor(count, resolveThreadCount(threads), [&](std::size_t i) {
        out[i] = encodeDistractor(sources, seed, i, single).reference;
        const std::lock_guard lock(progressMutex);
        ++done;
        if (progress)
            progress(done, count);
    });
    return out;
}

}  // namespace srs
