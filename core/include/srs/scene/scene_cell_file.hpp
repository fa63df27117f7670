#pragma once
// The versioned binary Scene cell file (.srsc).
//
// Layout (little-endian): magic "SRSC\r\n\x1a\n"; u32 format version; u64
// parameters hash; u32 length + the parameters JSON; u8 flags (1 depth,
// 2 greyscale); i32 width, height; i32 working width, height, u8 sideways motion
// (0 left, 1 right, 2 none; version 2: version 1 files, without them, are read as
// encoded at the frame size, moved right); u8 descriptor storage (version 3: 0 f32,
// 1 f16, 2 i8 = round(x · 127); older files are f32); per channel H, S, V: u8 channel,
// u32 rows, u32 descriptor length (64), rows x (6 f32 + i8) localisation, rows x 64
// descriptors in that storage; u32 warning count + (u32 length + bytes) each; u64 FNV-1a of
// every byte before it. Any truncation or changed byte is detected.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "srs/scene/scene_cell.hpp"

namespace srs {

inline constexpr std::uint32_t kSceneCellFormatVersion =
    3;  ///< 3: + descriptor storage; 2: + working size; 1 and 2 are read

[[nodiscard]] std::string serialiseSceneCell(const SceneCell& cell);
/// Throws Error(Corrupt) naming `source` and what is wrong.
[[nodiscard]] SceneCell deserialiseSceneCell(std::string_view bytes, std::string_view source);

/// Writes atomically (temporary file, then rename); throws Error(Io).
void writeSceneCell(const std::filesystem::path& file, const SceneCell& cell);
[[nodiscard]] SceneCell readSceneCell(const std::filesystem::path& file);

}  // namespace srs
