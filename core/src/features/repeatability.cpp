#include "srs/features/repeatability.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <tuple>

#include "srs/error.hpp"
#include "srs/file_system.hpp"

namespace srs {
namespace {

constexpr double kNormalisedRadius = 30.0;

cv::Point2d apply(const cv::Matx33d& h, double x, double y) {
    const double w = h(2, 0) * x + h(2, 1) * y + h(2, 2);
    return {(h(0, 0) * x + h(0, 1) * y + h(0, 2)) / w, (h(1, 0) * x + h(1, 1) * y + h(1, 2)) / w};
}

// |det| of the Jacobian of the homography at (x, y): the local area scale.
double areaScale(const cv::Matx33d& h, double x, double y) {
    const double w = h(2, 0) * x + h(2, 1) * y + h(2, 2);
    const double u = h(0, 0) * x + h(0, 1) * y + h(0, 2);
    const double v = h(1, 0) * x + h(1, 1) * y + h(1, 2);
    const double j00 = (h(0, 0) * w - u * h(2, 0)) / (w * w);
    const double j01 = (h(0, 1) * w - u * h(2, 1)) / (w * w);
    const double j10 = (h(1, 0) * w - v * h(2, 0)) / (w * w);
    const double j11 = (h(1, 1) * w - v * h(2, 1)) / (w * w);
    return std::abs(j00 * j11 - j01 * j10);
}

bool inside(const cv::Point2d& p, cv::Size size) {
    return p.x >= 0 && p.y >= 0 && p.x <= size.width - 1 && p.y <= size.height - 1;
}

}  // namespace

double circleOverlapError(double r1, double r2, double d) noexcept {
    if (!(r1 > 0) || !(r2 > 0)) {
        return 1.0;
    }
    const double pi = std::numbers::pi;
    const double a1 = pi * r1 * r1;
    const double a2 = pi * r2 * r2;
    double intersection = 0;
    if (d >= r1 + r2) {
        intersection = 0;
    } else if (d <= std::abs(r1 - r2)) {
        intersection = std::min(a1, a2);
    } else {
        // Two circular segments (lens area).
        const double c1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2 * d * r1), -1.0, 1.0);
        const double c2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2 * d * r2), -1.0, 1.0);
        const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
        intersection =
            r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - 0.5 * std::sqrt(std::max(0.0, k));
    }
    return 1.0 - intersection / (a1 + a2 - intersection);
}

double regionOverlapError(const ScaleRegion& a, const ScaleRegion& b,
                          const cv::Matx33d& homography) noexcept {
    const cv::Point2d centre = apply(homography, a.x, a.y);
    const double mappedRadius = a.radius * std::sqrt(areaScale(homography, a.x, a.y));
    if (!(mappedRadius > 0)) {
        return 1.0;
    }
    const double k = kNormalisedRadius / mappedRadius;
    return circleOverlapError(kNormalisedRadius, b.radius * k,
                              std::hypot(centre.x - b.x, centre.y - b.y) * k);
}

RepeatabilityScore scoreRepeatability(const std::vector<ScaleRegion>& regions1,
                                      const std::vector<ScaleRegion>& regions2,
                                      const cv::Matx33d& homography, cv::Size size1, cv::Size size2,
                                      const std::vector<std::pair<int, int>>& matches,
                                      double maxOverlapError) {
    const cv::Matx33d inverse = homography.inv();
    std::vector<char> common1(regions1.size());
    std::vector<char> common2(regions2.size());
    std::vector<cv::Point2d> mapped(regions1.size());
    std::vector<double> mappedRadius(regions1.size());
    RepeatabilityScore score;
    for (std::size_t i = 0; i < regions1.size(); ++i) {
        mapped[i] = apply(homography, regions1[i].x, regions1[i].y);
        mappedRadius[i] =
            regions1[i].radius * std::sqrt(areaScale(homography, regions1[i].x, regions1[i].y));
        common1[i] = inside(mapped[i], size2);
        score.keypoints1 += common1[i];
    }
    for (std::size_t j = 0; j < regions2.size(); ++j) {
        common2[j] = inside(apply(inverse, regions2[j].x, regions2[j].y), size1);
        score.keypoints2 += common2[j];
    }
    // Candidate pairs (error, i, j), then a greedy one-to-one assignment.
    std::vector<std::tuple<double, int, int>> candidates;
    for (std::size_t i = 0; i < regions1.size(); ++i) {
        if (!common1[i]) {
            continue;
        }
        const double k = kNormalisedRadius / mappedRadius[i];
        for (std::size_t j = 0; j < regions2.size(); ++j) {
            if (!common2[j]) {
                continue;
            }
            const double d = std::hypot(mapped[i].x - regions2[j].x, mapped[i].y - regions2[j].y);
            if (d >= mappedRadius[i] + regions2[j].radius) {
                continue;  // disjoint
            }
            const double e = circleOverlapError(kNormalisedRadius, regions2[j].radius * k, d * k);
            if (e < maxOverlapError) {
                candidates.emplace_back(e, static_cast<int>(i), static_cast<int>(j));
            }
        }
    }
    std::sort(candidates.begin(), candidates.end());
    std::vector<char> used1(regions1.size());
    std::vector<char> used2(regions2.size());
    for (const auto& [e, i, j] : candidates) {
        if (!used1[i] && !used2[j]) {
            used1[i] = used2[j] = 1;
            ++score.correspondences;
        }
    }
    const int denominator = std::min(score.keypoints1, score.keypoints2);
    score.repeatability =
        denominator > 0 ? static_cast<double>(score.correspondences) / denominator : 0;
    for (const auto& [i, j] : matches) {
        if (i < 0 || j < 0 || i >= static_cast<int>(regions1.size()) ||
            j >= static_cast<int>(regions2.size())) {
            throwBadInput("scoreRepeatability: match (" + std::to_string(i) + ", " +
                          std::to_string(j) + ") out of range");
        }
        if (!common1[i] || !common2[j]) {
            continue;
        }
        ++score.matches;
        if (regionOverlapError(regions1[i], regions2[j], homography) < maxOverlapError) {
            ++score.correctMatches;
        }
    }
    score.matchingScore =
        denominator > 0 ? static_cast<double>(score.correctMatches) / denominator : 0;
    return score;
}

cv::Matx33d readHomography(const std::filesystem::path& file) {
    requireRegularFile(file, "a homography");
    const std::string ext = file.extension().string();
    if (ext == ".xml" || ext == ".yml" || ext == ".yaml") {
        cv::Mat m;
        try {
            cv::FileStorage fs(file.string(), cv::FileStorage::READ);
            if (!fs.isOpened()) {
                throw Error(ErrorKind::Io, file.string() + ": cannot open the homography file");
            }
            for (const cv::FileNode node : fs.root()) {
                node >> m;
                if (!m.empty()) {
                    break;
                }
            }
        } catch (const cv::Exception& e) {
            throw Error(ErrorKind::Corrupt,
                        file.string() + ": not a readable homography (" + e.what() + ")");
        }
        if (m.rows != 3 || m.cols != 3) {
            throw Error(ErrorKind::Corrupt, file.string() + ": expected a 3x3 matrix");
        }
        cv::Mat d;
        m.convertTo(d, CV_64F);
        return cv::Matx33d(d.ptr<double>());
    }
    std::ifstream in(file);
    if (!in) {
        throw Error(ErrorKind::Io, file.string() + ": cannot open the homography file");
    }
    cv::Matx33d h;
    for (int k = 0; k < 9; ++k) {
        if (!(in >> h.val[k])) {
            throw Error(ErrorKind::Corrupt,
                        file.string() + ": expected nine numbers (a 3x3 homography), read " +
                            std::to_string(k));
        }
    }
    if (!std::isfinite(cv::determinant(h)) || std::abs(cv::determinant(h)) < 1e-15) {
        throw Error(ErrorKind::Corrupt, file.string() + ": the homography is singular");
    }
    return h;
}

}  // namespace srs
