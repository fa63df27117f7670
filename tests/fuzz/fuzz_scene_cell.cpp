// libFuzzer target: the .srsc reader (deserialiseSceneCell). Each input is read
// twice: as it is (the checksum catches almost every flip), and with its
// trailing FNV-1a checksum recomputed, so that the structural checks behind
// the checksum (counts, sizes, versions, finite values) are fuzzed too.
#include <cstring>

#include "fuzz_support.hpp"
#include "srs/error.hpp"
#include "srs/scene/scene_cell_file.hpp"

namespace {

std::uint64_t fnv1a(std::string_view bytes) {  // the .srsc checksum (scene_cell_file.cpp)
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ULL;
    }
    return h;
}

void read(std::string_view bytes) {
    try {
        const srs::SceneCell cell = srs::deserialiseSceneCell(bytes, "fuzz.srsc");
        (void)srs::serialiseSceneCell(cell);  // what was accepted can be written back
    } catch (const srs::Error&) {
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = srs::fuzz::asText(data, size);
    read(bytes);
    if (size >= 16) {
        std::string fixed(bytes);
        const std::uint64_t sum = fnv1a(std::string_view(fixed).substr(0, size - 8));
        std::memcpy(fixed.data() + size - 8, &sum, 8);  // little-endian, as written
        read(fixed);
    }
    return 0;
}
