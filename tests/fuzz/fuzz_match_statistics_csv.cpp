// libFuzzer target: the Π_s CSV reader (srs decide's input), and the decision
// on what it accepts.
#include "fuzz_support.hpp"
#include "srs/decision/match_statistics_csv.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const srs::MatchStatisticsTable table =
            srs::parseMatchStatisticsCsv(srs::fuzz::asText(data, size), "fuzz.csv");
        (void)srs::matchStatisticsToCsv(table.rows);
        if (!table.rows.empty())
            (void)srs::decideScene(table.rows, srs::Parameters{}.decision);
    } catch (const srs::Error&) {
    }
    return 0;
}
