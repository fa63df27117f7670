#include "srs/features/similarity_consistency.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "srs/error.hpp"

namespace srs {
namespace {

/// The two bins whose centres ((b + 0.5) w) are nearest u = value / w.
std::array<int, 2> nearestTwo(double u) {
    const int below = static_cast<int>(std::floor(u - 0.5));
    return {below, below + 1};
}

}  // namespace

SimilarityVote similarityConsistentMatches(const std::vector<float>& angleDifference,
                                           const std::vector<float>& log2ScaleRatio,
                                           double angleBinDegrees, double scaleBinOctaves) {
    if (angleDifference.size() != log2ScaleRatio.size())
        throw Error(ErrorKind::BadInput,
                    "similarity vote: " + std::to_string(angleDifference.size()) +
                        " angle differences but " + std::to_string(log2ScaleRatio.size()) +
                        " scale ratios");
    const auto badWidth = [](double w, double least) { return !(w == 0 || w >= least); };
    if (badWidth(angleBinDegrees, 1.0) || angleBinDegrees > 360)
        throw Error(ErrorKind::BadInput,
                    "similarity vote: the angle bin must be 0 (off) or "
                    "1-360 degrees");
    if (badWidth(scaleBinOctaves, 0.05) || scaleBinOctaves > 32)
        throw Error(ErrorKind::BadInput,
                    "similarity vote: the scale bin must be 0 (off) or "
                    "0.05-32 octaves");
    const std::size_t n = angleDifference.size();
    SimilarityVote out;
    out.kept.assign(n, 1);
    out.keptCount = static_cast<int>(n);
    if (n == 0 || (angleBinDegrees == 0 && scaleBinOctaves == 0))
        return out;
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(angleDifference[i]) || !std::isfinite(log2ScaleRatio[i]))
            throw Error(ErrorKind::BadInput,
                        "similarity vote: match " + std::to_string(i) + " is not finite");

    // angle: a whole number of bins around the circle
    const int angleBins = angleBinDegrees > 0
                              ? std::max(1, static_cast<int>(std::lround(360.0 / angleBinDegrees)))
                              : 1;
    const double angleWidth = 2 * std::numbers::pi / angleBins;
    std::vector<std::array<std::pair<int, int>, 4>> votes(n);
    std::map<std::pair<int, int>, int> count;
    for (std::size_t i = 0; i < n; ++i) {
        std::array<int, 2> a{0, 0};
        if (angleBinDegrees > 0) {
            double t = std::fmod(static_cast<double>(angleDifference[i]), 2 * std::numbers::pi);
            if (t < 0)
                t += 2 * std::numbers::pi;
            a = nearestTwo(t / angleWidth);
            for (int& b : a)
                b = ((b % angleBins) + angleBins) % angleBins;
        }
        std::array<int, 2> s{0, 0};
        if (scaleBinOctaves > 0)
            s = nearestTwo(std::clamp(static_cast<double>(log2ScaleRatio[i]), -16.0, 16.0) /
                           scaleBinOctaves);
        int k = 0;
        for (int ai = 0; ai < 2; ++ai)
            for (int si = 0; si < 2; ++si)
                votes[i][static_cast<std::size_t>(k++)] = {a[static_cast<std::size_t>(ai)],
                                                           s[static_cast<std::size_t>(si)]};
        // a dimension that is off (or one angle bin) gives the same bin twice: one vote
        auto& v = votes[i];
        std::sort(v.begin(), v.end());
        const auto end = std::unique(v.begin(), v.end());
        for (auto it = v.begin(); it != end; ++it)
            ++count[*it];
        std::fill(
            end, v.end(),
            std::pair<int, int>{std::numeric_limits<int>::min(), std::numeric_limits<int>::min()});
    }
    auto best = count.begin();
    for (auto it = count.begin(); it != count.end(); ++it)
        if (it->second > best->second)
            best = it;  // strict: ties stay with the smaller bin
    out.ran = true;
    out.angleBin = best->first.first;
    out.scaleBin = best->first.second;
    if (angleBinDegrees > 0) {
        const double centre = (out.angleBin + 0.5) * 360.0 / angleBins;
        out.turnDegrees = centre > 180.0 ? centre - 360.0 : centre;
    }
    if (scaleBinOctaves > 0)
        out.zoom = std::exp2((out.scaleBin + 0.5) * scaleBinOctaves);
    out.keptCount = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool voted =
            std::find(votes[i].begin(), votes[i].end(), best->first) != votes[i].end();
        out.kept[i] = voted ? 1 : 0;
        out.keptCount += voted ? 1 : 0;
    }
    return out;
}

}  // namespace srs
