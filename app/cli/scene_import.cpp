#include "scene_import.hpp"

#include "srs/error.hpp"
#include "srs/image/pictures.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs::cli {

NewScene encodeNewScene(const std::string& name, const std::string& place,
                        const std::vector<std::filesystem::path>& frames,
                        const std::vector<std::string>& tags, const Parameters& parameters) {
    if (frames.empty() || frames.size() > 2) throwBadInput("a scene has one or two frames");
    const SceneCapture capture = loadSceneCapture(frames[0], frames.size() > 1 ? frames[1] : std::filesystem::path());
    NewScene s;
    s.name = name;
    s.place = place;
    for (const auto& f : frames) s.framePaths.push_back(std::filesystem::absolute(f).lexically_normal().string());
    s.tags = tags;
    s.parametersJson = toJson(parameters, -1);
    s.cell = encodeScene(capture, parameters).cell;
    s.thumbnailPng = thumbnailPng(capture.f1);
    return s;
}

std::vector<ReferenceScene> loadReferences(const ReferenceDatabase& db) {
    std::vector<ReferenceScene> refs;
    for (const auto& summary : db.listScenes()) {
        auto record = db.scene(summary.id);
        refs.push_back({summary.name, summary.place, std::move(record.cell)});
    }
    return refs;
}

}  // namespace srs::cli
