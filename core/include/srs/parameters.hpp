#pragma once
// Every thesis parameter with its default, grouped by stage (SPEC.md §4).
// Readable and writable as JSON; every output of srs records the Parameters it used.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "srs/parameters/decision_parameters.hpp"
#include "srs/parameters/depth_parameters.hpp"
#include "srs/parameters/evaluation_parameters.hpp"
#include "srs/parameters/feature_parameters.hpp"
#include "srs/parameters/image_parameters.hpp"
#include "srs/parameters/saliency_parameters.hpp"
#include "srs/parameters/shortlist_parameters.hpp"

namespace srs {

struct Parameters {
    SaliencyParameters saliency;
    FeatureParameters features;
    DepthParameters depth;
    DecisionParameters decision;
    EvaluationParameters evaluation;
    ShortlistParameters shortlist;
    ImageParameters image;
};

/// Visits every group ("saliency", "features", "depth", "decision", "evaluation",
/// "shortlist", "image").
class GroupVisitor {
  public:
    virtual ~GroupVisitor() = default;
    virtual void group(std::string_view name, void (*describeGroup)(void*, FieldVisitor&),
                       void* groupObject) = 0;
};
void describe(Parameters& p, GroupVisitor& v);

/// JSON object {"saliency": {...}, "features": {...}, ...} with every key.
[[nodiscard]] std::string toJson(const Parameters& p, int indent = 2);

/// Reads a (possibly partial) JSON object over `base`: keys absent keep their
/// value from `base`. Unknown keys, wrong types and out-of-range values throw
/// Error(BadInput) naming `source`, the key and the allowed range.
[[nodiscard]] Parameters parametersFromJson(std::string_view json, std::string_view source,
                                            const Parameters& base = Parameters{});
[[nodiscard]] Parameters loadParameters(const std::filesystem::path& file,
                                        const Parameters& base = Parameters{});
void saveParameters(const Parameters& p, const std::filesystem::path& file);

/// Checks cross-field constraints (roi_min <= roi_max, ...); throws Error(BadInput).
void validate(const Parameters& p);

/// The most RANSAC trials one verification may make (features.ransac_runs ×
/// features.ransac_max_trials): at most a few seconds of fits per encoding (docs/reliability.md).
inline constexpr long long kMaxRansacTrials = 100000;

/// The most saliency work per frame: saliency.working_width × working_height ×
/// (n2_iterations + roi_max_iterations), the working pixels times the passes over them
/// (N2's iterations and the ROI search's). 24 passes at 4096×4096, a few seconds per
/// frame (docs/reliability.md); the thesis's 512×384 × (3 + 12) is 0.7 % of it.
inline constexpr long long kMaxSaliencyPassPixels = 24LL * 4096 * 4096;

/// 64-bit FNV-1a hash of the parameters that change an encoding (saliency,
/// features except threads, depth): equal hashes mean a cached encoding is reusable.
[[nodiscard]] std::uint64_t encodingHash(const Parameters& p);
[[nodiscard]] std::string encodingHashHex(const Parameters& p);
/// The encoding keys (those encodingHash reads) whose values differ, each as
/// "group.key FROM -> TO", in the order of describeParameters(); empty when the two
/// encode alike.
[[nodiscard]] std::vector<std::string> encodingDifferences(const Parameters& from,
                                                           const Parameters& to);

/// One line per key: "group.key  default  [min, max]  doc" (for --help).
[[nodiscard]] std::string describeParameters();

}  // namespace srs
