#pragma once
// Comparing a test scene with reference scenes (thesis sec 6.1-6.2.1): per
// channel one-to-one matching and RANSAC verification, the Matching matrix
// Ṁ_kp pooled over the channels, the rank correlations and G_c, then Π_s and
// the decision of sec 6.2.
#include <cstdint>
#include <string>
#include <vector>

#include "srs/decision/decision_trace.hpp"
#include "srs/decision/match_statistics.hpp"
#include "srs/decision/matching_matrix.hpp"
#include "srs/features/descriptor_matcher.hpp"
#include "srs/features/epipolar_verification.hpp"
#include "srs/features/similarity_consistency.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_cell.hpp"
#include "srs/variant.hpp"

namespace srs {

/// A reference scene as the query sees it.
struct ReferenceScene {
    std::string id;     ///< unique name
    std::string place;  ///< the place it shows (several snapshots may share one)
    SceneCell cell;
};

/// What matching one reference gave, per channel (for the correspondence views).
struct SceneComparison {
    std::array<MatchResult, 3> matches;  ///< mutual-ratio matches test→reference
    /// the (rotation, scale) vote before RANSAC (features.consistency_*); every match kept
    /// when it is off
    std::array<SimilarityVote, 3> similarity;
    std::array<EpipolarResult, 3> epipolar;  ///< RANSAC on each channel's kept matches; one
                                             ///< entry per match (0 for those left out)
    MatchingMatrix matching;                 ///< Ṁ_kp: the verified matches, pooled (eq 6.2)
    MatchStatisticRow row;                   ///< the Π_s row (eq 6.8)
};

/// Compares the test scene with one reference. Channels off in the variant's
/// mask are neither matched nor counted in N_1d; z is available only when
/// both scenes have depth. `seed` seeds the RANSAC of each channel.
[[nodiscard]] SceneComparison compareScenes(const SceneCell& test, const ReferenceScene& reference,
                                            const Parameters& parameters, const Variant& variant,
                                            std::uint64_t seed);

/// The Π_s row (eq 6.8) of a test/reference matching for the channels on in
/// `channels`: the verified matches of those channels and N_1d over them. A
/// channel's matches do not depend on the others, so for a matching of all
/// channels this equals compareScenes with that channel mask (what the
/// evaluator uses to decide the channel variants from one matching).
[[nodiscard]] MatchStatisticRow statisticRow(const MatchingMatrix& matching, const SceneCell& test,
                                             const ReferenceScene& reference,
                                             const Parameters& parameters,
                                             const ChannelMask& channels);

/// compareScenes against every reference, `threads` workers (0: all) over the
/// references; each reference's RANSAC is seeded from (seed, the reference's
/// content: its keypoints), never from its row, so adding, removing or
/// reordering other references leaves its Π_s row unchanged. The matching half
/// of queryScene, for callers that decide from it themselves.
[[nodiscard]] std::vector<SceneComparison> compareWithReferences(
    const SceneCell& test, const std::vector<ReferenceScene>& references,
    const Parameters& parameters, const Variant& variant, std::uint64_t seed, int threads = 0);

struct QueryResult {
    std::vector<SceneComparison> comparisons;  ///< one per reference, in order
    DecisionTrace trace;                       ///< Π_s, Δ_s, Ξ_s, D_t, D_f
    double milliseconds = 0;                   ///< compareMilliseconds + decideMilliseconds
    double compareMilliseconds = 0;            ///< the comparisons
    double decideMilliseconds = 0;             ///< the decision from Π_s
};

/// The test scene against every reference, `threads` workers (0: all) over the
/// references; the same result for any thread count. Each reference's RANSAC is
/// seeded from (seed, its content), and run k of N_iter uses seed k (sec 7.2).
[[nodiscard]] QueryResult queryScene(const SceneCell& test,
                                     const std::vector<ReferenceScene>& references,
                                     const Parameters& parameters, const Variant& variant,
                                     std::uint64_t seed, int threads = 0);
/// The same, deciding with `decision` instead of parameters.decision (the
/// calibrated floors of decision_calibration.hpp).
[[nodiscard]] QueryResult queryScene(const SceneCell& test,
                                     const std::vector<ReferenceScene>& references,
                                     const Parameters& parameters, const Variant& variant,
                                     std::uint64_t seed, int threads,
                                     const DecisionParameters& decision);

}  // namespace srs
