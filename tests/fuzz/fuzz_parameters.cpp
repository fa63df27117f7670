// libFuzzer target: the parameters reader (parametersFromJson), and the
// round trip of what it accepts: toJson of accepted parameters reads back to
// the same JSON.
#include <cstdlib>

#include "fuzz_support.hpp"
#include "srs/error.hpp"
#include "srs/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const srs::Parameters p =
            srs::parametersFromJson(srs::fuzz::asText(data, size), "fuzz.json");
        const std::string json = srs::toJson(p);
        if (srs::toJson(srs::parametersFromJson(json, "round trip")) != json)
            std::abort();  // accepted parameters must survive their own JSON
    } catch (const srs::Error&) {
    }
    return 0;
}
