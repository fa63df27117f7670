#include "scene_import_job.hpp"

#include <QFileInfo>

#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs::studio {

ImportItems importItemsFromFiles(const QStringList& files) {
    if (files.isEmpty() || files.size() > 2)
        throwBadInput(
            "import: pick one image (a single frame) or two (a sideways pair: f1, f2); got " +
            std::to_string(files.size()));
    ImportItem item;
    item.name = QFileInfo(files[0]).completeBaseName().toStdString();
    for (const QString& f : files)
        item.frames.emplace_back(f.toStdString());
    return {{item}, {}};
}

const std::vector<FramePattern>& folderPatternPresets() {
    static const std::vector<FramePattern> presets = {
        {"*_left.*", "*_right.*"}, {"*/view1.*", "*/view5.*"}, {"*L.*", "*R.*"}, {"*.*", ""}};
    return presets;
}

ImportItems importItemsFromFolder(const QString& folder, const FramePattern& pattern) {
    const PatternScenes found = findPatternScenes(folder.toStdString(), pattern);
    ImportItems out;
    for (const auto& s : found.scenes)
        out.items.push_back({s.name, {}, s.frames, {}});
    for (const auto& s : found.skipped)
        out.skipped << QString::fromStdString(s);
    if (out.items.empty())
        throwBadInput(folder.toStdString() + ": no scenes match \"" + pattern.first +
                      (pattern.second.empty() ? std::string() : "\" / \"" + pattern.second) + "\"");
    return out;
}

ImportItems importItemsFromDrop(const QStringList& paths) {
    if (paths.isEmpty())
        throwBadInput("import: nothing was dropped");
    for (const QString& p : paths)
        if (!QFileInfo::exists(p))
            throwBadInput(p.toStdString() + ": no such file or folder");
    if (paths.size() == 1 && QFileInfo(paths[0]).isDir()) {
        const auto& presets = folderPatternPresets();
        for (const auto& pattern : presets)
            if (!findPatternScenes(paths[0].toStdString(), pattern).scenes.empty())
                return importItemsFromFolder(paths[0], pattern);
        return importItemsFromFolder(paths[0], presets.back());  // names the folder: no scene
    }
    if (paths.size() == 1 && QFileInfo(paths[0]).suffix().toLower() == QStringLiteral("json"))
        return importItemsFromManifest(paths[0]);
    for (const QString& p : paths) {
        if (QFileInfo(p).isDir())
            throwBadInput(p.toStdString() +
                          ": a folder dropped with other things; drop one folder on its own");
        if (!isImageFile(p.toStdString()))
            throwBadInput(p.toStdString() +
                          ": not an image (drop images, one folder or one manifest .json)");
    }
    QStringList sorted = paths;
    sorted.sort();
    if (sorted.size() <= 2)
        return importItemsFromFiles(sorted);
    ImportItems out;  // one single-frame scene per image
    for (const QString& p : sorted)
        out.items.push_back(importItemsFromFiles({p}).items.front());
    return out;
}

ImportItems importItemsFromManifest(const QString& manifest) {
    const RecognitionManifest m = readRecognitionManifest(manifest.toStdString());
    ImportItems out;
    for (const auto& r : m.references)
        out.items.push_back({r.id, r.place, r.frames, {}});
    if (out.items.empty())
        throwBadInput(manifest.toStdString() + ": the manifest has no references");
    return out;
}

std::vector<std::string> StudioImportReferences::sceneNames() const {
    std::vector<std::string> out;
    out.reserve(database_.scenes.size());
    for (const auto& s : database_.scenes)
        out.push_back(s.name);
    return out;
}

std::vector<IndexedReference> StudioImportReferences::referencesFor(
    const SceneCell& test, const Parameters& parameters) const {
    std::vector<IndexedReference> out;
    if (const auto shortlisted = database_.shortlist(test, parameters)) {
        for (const int index : *shortlisted)
            out.push_back({index, database_.reference(index)});
        return out;
    }
    const auto& all = database_.references();
    out.reserve(all.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        out.push_back({int(i), all[i]});
    return out;
}

}  // namespace srs::studio
