#include "scene_import_job.hpp"

#include <QFileInfo>
#include <numeric>
#include <set>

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

std::vector<ImportCandidate> examineImports(
    const std::vector<ImportItem>& items, const StudioDatabase* database,
    const Parameters& parameters, const std::function<bool(int, int, const QString&)>& step,
    const std::function<void(ImportCandidate&)>& each) {
    std::set<std::string> taken;
    if (database != nullptr)
        for (const auto& s : database->scenes)
            taken.insert(s.name);
    std::vector<ImportCandidate> out;
    // Each item is compared with the database's references (all of them, or the
    // shortlist of a large database, docs/scale.md), then the candidates added so far.
    std::vector<ReferenceScene> candidateReferences;
    std::vector<int> candidateOfReference;  // per added candidate reference: its index in out
    const int total = int(items.size());
    for (int i = 0; i < total; ++i) {
        const ImportItem& item = items[std::size_t(i)];
        if (step && !step(i, total, QString::fromStdString(item.name)))
            return out;
        ImportCandidate c;
        c.item = item;
        c.name = item.name.empty() ? std::string("scene") : item.name;
        for (int k = 2; taken.count(c.name); ++k)
            c.name = item.name + "-" + std::to_string(k);
        taken.insert(c.name);
        try {
            c.scene = encodeNewScene(c.name, item.place.empty() ? c.name : item.place, item.frames,
                                     item.tags, parameters);
        } catch (const std::exception& e) {
            c.error = QString::fromStdString(e.what());
            c.add = false;
            if (each)
                each(c);
            out.push_back(std::move(c));
            continue;
        }
        std::vector<ReferenceScene> references;
        std::vector<int> databaseIndexOf;  // per database reference compared: its scene index
        if (database != nullptr) {
            if (const auto shortlisted = database->shortlist(c.scene.cell, parameters)) {
                for (const int index : *shortlisted) {
                    references.push_back(database->reference(index));
                    databaseIndexOf.push_back(index);
                }
            } else {
                references = database->references();
                databaseIndexOf.resize(references.size());
                std::iota(databaseIndexOf.begin(), databaseIndexOf.end(), 0);
            }
        }
        const std::size_t databaseReferences = references.size();
        references.insert(references.end(), candidateReferences.begin(), candidateReferences.end());
        if (!references.empty()) {
            QueryResult q = queryScene(c.scene.cell, references, parameters, Variant{}, 0);
            if (const auto* m = q.trace.match()) {
                c.matchesExisting = true;
                c.matchedReference = m->referenceId;
                // Π_s is in the order of `references`: the database's scenes, then
                // the candidates added so far
                const std::size_t k = *q.trace.candidate;
                if (k < databaseReferences)
                    c.matchedIndex = databaseIndexOf[k];
                else
                    c.matchedCandidate = candidateOfReference[k - databaseReferences];
                c.comparison = std::move(q.comparisons[k]);
                c.add = false;  // the user decides
            }
            c.trace = std::move(q.trace);
        }
        if (each)
            each(c);
        if (c.add && c.error.isEmpty()) {  // the later items are compared with it too
            candidateReferences.push_back({c.name, c.scene.place, c.scene.cell});
            candidateOfReference.push_back(int(out.size()));
        }
        out.push_back(std::move(c));
    }
    if (step)
        step(total, total, {});
    return out;
}

std::vector<std::int64_t> commitImports(
    const QString& path, const std::vector<ImportCandidate>& candidates,
    const std::function<bool(int, int, const QString&)>& step,
    const std::function<void(const QString&, std::int64_t)>& committed) {
    auto db = ReferenceDatabase::open(path.toStdString());
    int total = 0;
    for (const auto& c : candidates)
        total += c.add && c.error.isEmpty() ? 1 : 0;
    std::vector<std::int64_t> ids;
    for (const auto& c : candidates) {
        if (!c.add || !c.error.isEmpty())
            continue;
        const QString name = QString::fromStdString(c.name);
        if (step && !step(int(ids.size()), total, name))
            break;
        const std::int64_t id = db.addScene(c.scene);  // one transaction
        ids.push_back(id);
        if (committed)
            committed(name, id);
    }
    return ids;
}

}  // namespace srs::studio
