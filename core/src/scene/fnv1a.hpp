#pragma once
// FNV-1a, 64 bit, over the bytes fed to it: the content hashes of the scene stage
// (a reference's RANSAC seed key, the calibration's scene fingerprints and hash).
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace srs::detail {

class Fnv1a {
  public:
    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) {
            h_ ^= p[i];
            h_ *= 1099511628211ULL;
        }
    }
    /// The length, then the characters.
    void text(std::string_view s) {
        const auto n = static_cast<std::uint64_t>(s.size());
        bytes(&n, sizeof n);
        bytes(s.data(), s.size());
    }
    template <class T>
    void value(T v) {
        bytes(&v, sizeof v);
    }
    [[nodiscard]] std::uint64_t get() const { return h_; }

  private:
    std::uint64_t h_ = 14695981039346656037ULL;
};

}  // namespace srs::detail
