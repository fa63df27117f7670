#include "srs/database/scene_import.hpp"

#include "srs/error.hpp"
#include "srs/image/pictures.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs {

NewScene encodeNewScene(const std::string& name, const std::string& place,
                        const std::vector<std::filesystem::path>& frames,
                        const std::vector<std::string>& tags, const Parameters& parameters,
                        const EncodingOptions& options) {
    const SceneCapture capture = loadSceneCapture(frames, name);
    return newSceneOf(name, place, capture, encodeScene(capture, parameters, options).cell, tags, parameters);
}

NewScene newSceneOf(const std::string& name, const std::string& place, const SceneCapture& capture,
                    const SceneCell& cell, const std::vector<std::string>& tags, const Parameters& parameters) {
    NewScene s;
    s.name = name;
    s.place = place;
    for (const auto& f : {capture.f1Path, capture.f2Path})
        if (!f.empty()) s.framePaths.push_back(std::filesystem::absolute(f).lexically_normal().string());
    s.tags = tags;
    s.parametersJson = toJson(parameters, -1);
    s.cell = cell;
    s.thumbnailPng = thumbnailPng(capture.f1);
    return s;
}

NewScene newSceneOf(const SceneRecord& record) {
    NewScene s;
    s.name = record.summary.name;
    s.place = record.summary.place;
    s.framePaths = record.summary.framePaths;
    s.thumbnailPng = record.thumbnailPng;
    s.tags = record.summary.tags;
    s.notes = record.summary.notes;
    s.parametersJson = record.parametersJson;
    s.cell = record.cell;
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

}  // namespace srs
