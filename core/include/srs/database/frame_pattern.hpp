#pragma once
// Scenes of a folder named by a pattern, for importing references in bulk:
// pairs such as `*_left.*` / `*_right.*` (files side by side) or
// `*/view1.*` / `*/view5.*` (one folder per scene, the Middlebury layout), or
// single frames with one pattern (`*.jpg`).
//
// The patterns are globs over the file's path relative to the folder, with
// '/' as separator: `*` matches any run of characters but '/', `?` one such
// character, everything else itself (case-sensitive). The text the first `*`
// matched names the scene; f1 matches the first pattern, f2 the second with
// the same name. Only image files count (png jpg jpeg ppm pgm pnm bmp tif
// tiff webp, any case).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace srs {

struct FramePattern {
    std::string first;   ///< f1, e.g. "*_left.*"
    std::string second;  ///< f2, e.g. "*_right.*"; empty: single-frame scenes
};

struct PatternScene {
    std::string name;                           ///< what the first `*` matched
    std::vector<std::filesystem::path> frames;  ///< f1[, f2], absolute
};

struct PatternScenes {
    std::vector<PatternScene> scenes;  ///< by name
    std::vector<std::string> skipped;  ///< "path: why" (no partner, a second file for one name)
};

/// An image file by its extension (png, jpg, jpeg, ppm, pgm, pnm, bmp, tif,
/// tiff, webp; any case): what a folder import looks at.
[[nodiscard]] bool isImageFile(const std::filesystem::path& p);

/// Matches `text` against the glob `pattern`; on success returns what the
/// first `*` matched (empty when the pattern has none), shortest first.
[[nodiscard]] std::optional<std::string> globMatch(std::string_view pattern, std::string_view text);

/// The scenes of `folder` (searched recursively) by `pattern`. Throws
/// Error(Io) naming the folder when it is missing, Error(BadInput) for an
/// empty first pattern or one without `*`.
[[nodiscard]] PatternScenes findPatternScenes(const std::filesystem::path& folder,
                                              const FramePattern& pattern);

}  // namespace srs
