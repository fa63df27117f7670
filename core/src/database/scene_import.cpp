#include "srs/database/scene_import.hpp"

#include "srs/error.hpp"
#include "srs/image/pictures.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs {

NewScene encodeNewScene(const std::string& name, const std::string& place,
                        const std::vector<std::filesystem::path>& frames,
                        const std::vector<std::string>& tags, const Parameters& parameters,
                        const EncodingOptions& options) {
    const SceneCapture capture =
        loadSceneCapture(frames, name, ImageLimits::from(parameters.image));
    return newSceneOf(name, place, capture, encodeSceneCell(capture, parameters, options), tags,
                      parameters);
}

NewScene newSceneOf(const std::string& name, const std::string& place, const SceneCapture& capture,
                    const SceneCell& cell, const std::vector<std::string>& tags,
                    const Parameters& parameters) {
    NewScene s;
    s.name = name;
    s.place = place;
    for (const auto& f : {capture.f1Path, capture.f2Path})
        if (!f.empty())
            s.framePaths.push_back(std::filesystem::absolute(f).lexically_normal().string());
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
    s.restoreId = record.summary.id;  // re-added (undo of a removal): the same id and time
    s.restoreCreated = record.summary.created;
    return s;
}

std::vector<ReferenceScene> loadReferences(const ReferenceDatabase& db,
                                           std::vector<std::string>* skipped,
                                           std::vector<std::int64_t>* ids) {
    std::vector<ReferenceScene> refs;
    for (const auto& summary : db.listScenes()) {
        try {
            auto record = db.scene(summary.id);
            refs.push_back({summary.name, summary.place, std::move(record.cell)});
            if (ids)
                ids->push_back(summary.id);
        } catch (const Error& e) {
            if (!skipped || e.kind() != ErrorKind::Corrupt)
                throw;
            skipped->push_back("scene " + std::to_string(summary.id) + " (\"" + summary.name +
                               "\") is damaged and left out of the query: " + e.what());
        }
    }
    return refs;
}

}  // namespace srs
