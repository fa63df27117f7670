#pragma once
// What the database file says of itself: its SQLite application id, and how it writes
// hashes, 16 hex digits (parameters, vocabularies, scene keys) and the hash stored with
// each Scene cell (cell_hashes, schema 6), FNV-1a of its serialised bytes. Shared by the
// database and its recovery, which reads a damaged file without opening it as one.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "../scene/fnv1a.hpp"

namespace srs::detail {

inline constexpr int kApplicationId = 0x53525344;  // "SRSD"

inline std::string hashHex(std::uint64_t h) {
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
}

/// A hash as hashHex writes it (1 to 16 hex digits, either case), or nullopt for text
/// that is not one (a tampered row).
inline std::optional<std::uint64_t> hashFromHex(std::string_view text) {
    std::uint64_t h = 0;
    if (text.empty() || text.size() > 16 ||
        text.find_first_not_of("0123456789abcdefABCDEF") != std::string_view::npos)
        return std::nullopt;
    (void)std::from_chars(text.data(), text.data() + text.size(), h, 16);
    return h;
}

/// FNV-1a of a serialised Scene cell, 16 hex digits.
inline std::string cellHashOf(std::string_view bytes) {
    Fnv1a h;
    h.bytes(bytes.data(), bytes.size());
    return hashHex(h.get());
}

}  // namespace srs::detail
