#pragma once
// What the database file says of itself: its SQLite application id, and how it writes
// hashes, 16 hex digits (parameters, vocabularies, scene keys) and the hash stored with
// each Scene cell (cell_hashes, schema 6), FNV-1a of its serialised bytes. Shared by the
// database and its recovery, which reads a damaged file without opening it as one.
#include <cstdint>
#include <cstdio>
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

/// FNV-1a of a serialised Scene cell, 16 hex digits.
inline std::string cellHashOf(std::string_view bytes) {
    Fnv1a h;
    h.bytes(bytes.data(), bytes.size());
    return hashHex(h.get());
}

}  // namespace srs::detail
