#include "srs/session/demo_database.hpp"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <vector>

#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"
#include "srs/parameters.hpp"

namespace srs {

namespace {
struct DemoScene {
    const char* name;
    const char* f1;
    const char* f2;  ///< nullptr: a single frame
};
// aloeL/aloeR (Middlebury, via opencv-doc) and right.jpg/left.jpg: sideways pairs; the
// rest single frames. right.jpg -> left.jpg is the order in which the encoder finds the
// flow of a camera moving right (the other order is reported as "frames swapped").
const DemoScene kReferences[] = {
    {"aloe", "aloeL.jpg", "aloeR.jpg"}, {"stereo_pair", "right.jpg", "left.jpg"},
    {"graffiti", "graf1.png", nullptr}, {"box", "box.png", nullptr},
    {"leuven", "leuvenA.jpg", nullptr},
};
struct DemoTest {
    const char* id;
    const char* frame;
    const char* expect;  ///< nullptr: a negative
};
const DemoTest kTests[] = {
    {"graffiti_view3", "graf3.png", "graffiti"},
    {"box_in_scene", "box_in_scene.png", "box"},
    {"leuven_b", "leuvenB.jpg", "leuven"},
    {"baboon", "baboon.jpg", nullptr},
};

void removeDatabaseFiles(const std::filesystem::path& file) {
    std::error_code ec;
    for (const char* suffix : {"", "-wal", "-shm"})
        std::filesystem::remove(file.string() + suffix, ec);
}
}  // namespace

DemoDatabaseBuilder::DemoDatabaseBuilder(std::filesystem::path samples,
                                         std::filesystem::path database)
    : samples_(std::move(samples)), database_(std::move(database)) {}

int DemoDatabaseBuilder::sceneCount() {
    return int(std::size(kReferences));
}

std::filesystem::path DemoDatabaseBuilder::manifestPathFor(const std::filesystem::path& database) {
    std::string p = database.string();
    if (p.size() >= 6 && p.compare(p.size() - 6, 6, ".srsdb") == 0)
        p.resize(p.size() - 6);
    return p + ".tests.json";
}

bool DemoDatabaseBuilder::run(const JobStep& step) const {
    auto sample = [&](const char* name) {
        auto path = samples_ / name;
        if (!std::filesystem::exists(path))
            throwBadInput(path.string() +
                          ": demo photo not found (install the opencv-doc package, or set "
                          "SRS_OPENCV_SAMPLES)");
        return path;
    };
    for (const auto& s : kReferences) {
        (void)sample(s.f1);
        if (s.f2 != nullptr)
            (void)sample(s.f2);
    }
    const auto folder = std::filesystem::absolute(database_).parent_path();
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec)
        throw Error(ErrorKind::Io, folder.string() + ": cannot create the folder");
    const std::filesystem::path part = database_.string() + ".part";
    removeDatabaseFiles(part);

    const Parameters parameters;
    const int total = sceneCount();
    bool cancelled = false;
    {
        auto db = ReferenceDatabase::create(part);
        int done = 0;
        for (const auto& s : kReferences) {
            if (step && !step(done, total, s.name)) {
                cancelled = true;
                break;
            }
            std::vector<std::filesystem::path> frames{sample(s.f1)};
            if (s.f2 != nullptr)
                frames.push_back(sample(s.f2));
            NewScene scene =
                encodeNewScene(s.name, s.name, frames, {"demo", "opencv-doc"}, parameters);
            scene.notes = "Demo scene from the opencv-doc samples.";
            (void)db.addScene(scene);
            ++done;
        }
        if (!cancelled && step && !step(total, total, {}))
            cancelled = true;
    }  // the database is closed here
    if (cancelled) {
        removeDatabaseFiles(part);
        return false;
    }
    removeDatabaseFiles(database_);
    std::filesystem::rename(part, database_, ec);
    if (ec)
        throw Error(ErrorKind::Io,
                    database_.string() + ": cannot write the demo database (" + ec.message() + ")");

    nlohmann::ordered_json references = nlohmann::ordered_json::array();
    for (const auto& s : kReferences) {
        nlohmann::ordered_json frames = {sample(s.f1).string()};
        if (s.f2 != nullptr)
            frames.push_back(sample(s.f2).string());
        references.push_back({{"id", s.name}, {"frames", frames}});
    }
    nlohmann::ordered_json tests = nlohmann::ordered_json::array();
    for (const auto& t : kTests)
        tests.push_back({{"id", t.id},
                         {"frames", {sample(t.frame).string()}},
                         {"expect", t.expect != nullptr ? nlohmann::ordered_json(t.expect)
                                                        : nlohmann::ordered_json()}});
    const nlohmann::ordered_json manifest = {
        {"name", "srs-studio demo"},
        {"kind", "recognition"},
        {"description", "Tests over the opencv-doc photos against the demo database."},
        {"references", references},
        {"tests", tests}};
    const auto manifestPath = manifestPathFor(database_);
    std::ofstream out(manifestPath, std::ios::binary | std::ios::trunc);
    out << manifest.dump(4) << '\n';
    if (!out.flush())
        throw Error(ErrorKind::Io, manifestPath.string() + ": cannot write the demo manifest");
    return true;
}

}  // namespace srs
