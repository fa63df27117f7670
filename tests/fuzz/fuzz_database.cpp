// libFuzzer target: a reference database (.srsdb) whose bytes are fuzzed, as a
// tampered or damaged file would be: open it (the schema checks and
// migrations), list it, and read every scene, its parameters, its thumbnail and
// the shortlist index. Every failure must be an srs::Error naming the problem.
#include "fuzz_support.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = srs::fuzz::writeScratch("fuzz.srsdb", srs::fuzz::asText(data, size));
    std::filesystem::remove(file.string() + "-wal");
    std::filesystem::remove(file.string() + "-shm");
    try {
        auto db = srs::ReferenceDatabase::open(file);
        for (const auto& summary : db.listScenes()) {
            try {
                (void)db.scene(summary.id);
                (void)db.thumbnail(summary.id);
                (void)db.parametersJsonOf(summary.id);
            } catch (const srs::Error&) {
            }
        }
        try {
            if (const auto vocabulary = db.shortlistVocabulary())
                (void)db.shortlistVectors(*vocabulary);
        } catch (const srs::Error&) {
        }
    } catch (const srs::Error&) {
    }
    return 0;
}
