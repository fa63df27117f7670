#pragma once
// Data-set manifests (../shared/data/README.md): recognition sets with
// references and tests, depth sets with true disparity.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace srs {

struct Parameters;

struct ManifestScene {
    std::string id;
    std::vector<std::filesystem::path> frames;  ///< absolute; one (no depth) or two (sideways pair)
    std::string place;                          ///< references: the place (default: the id)
    std::vector<std::string> expect;  ///< tests: acceptable reference ids; empty = negative
};

struct RecognitionManifest {
    std::filesystem::path file;
    std::string name;
    std::vector<ManifestScene> references;
    std::vector<ManifestScene> tests;
    std::string parametersJson;  ///< the manifest's "parameters" object ("" when absent)

    [[nodiscard]] const ManifestScene* reference(const std::string& id) const;
    /// The places a test may be matched to (the places of its expected references).
    [[nodiscard]] std::vector<std::string> expectedPlaces(const ManifestScene& test) const;
};

struct DepthPair {
    std::string id;
    std::vector<std::filesystem::path> frames;  ///< exactly two
    std::filesystem::path disparity;            ///< true disparity of frames[0] × scale
    double disparityScale = 1.0;
    double invalidValue = 0.0;
};

struct DepthManifest {
    std::filesystem::path file;
    std::string name;
    std::vector<DepthPair> pairs;
};

/// Reads and checks a recognition manifest: JSON, kind, unknown keys, duplicate
/// ids, missing frame files, one or two frames, `expect` naming an absent
/// reference. Throws Error(BadInput) naming the file and the entry.
[[nodiscard]] RecognitionManifest readRecognitionManifest(const std::filesystem::path& file);
[[nodiscard]] DepthManifest readDepthManifest(const std::filesystem::path& file);
/// The same checks on a manifest's text; `file` names it and anchors its relative frame paths.
[[nodiscard]] RecognitionManifest recognitionManifestFromJson(std::string_view text,
                                                              const std::filesystem::path& file);
[[nodiscard]] DepthManifest depthManifestFromJson(std::string_view text,
                                                  const std::filesystem::path& file);

/// The parameters a manifest's scenes are encoded with: `base` with the manifest's own
/// "parameters" object applied over it (`base` itself when it has none). `srs evaluate` and
/// `srs db add --manifest` both use this. Throws Error(BadInput) naming the manifest.
[[nodiscard]] Parameters encodingParametersOf(const RecognitionManifest& manifest,
                                              const Parameters& base);

}  // namespace srs
