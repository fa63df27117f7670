#include "srs/session/import_review.hpp"

#include <cstdio>
#include <set>

#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"

namespace srs {

DatabaseImportReferences::DatabaseImportReferences(ReferenceDatabase& db)
    : db_(db), scenes_(db.listScenes()) {}

std::vector<std::string> DatabaseImportReferences::sceneNames() const {
    std::vector<std::string> out;
    out.reserve(scenes_.size());
    for (const auto& s : scenes_)
        out.push_back(s.name);
    return out;
}

std::vector<IndexedReference> DatabaseImportReferences::referencesFor(
    const SceneCell& test, const Parameters& parameters) const {
    const auto& sp = parameters.shortlist;
    const std::size_t k = std::size_t(sp.k);
    const bool shortlisted = !noIndex_ && k > 0 && k < scenes_.size() &&
                             scenes_.size() >= std::size_t(sp.exhaustiveBelow);
    if (shortlisted && !searcher_) {
        try {
            if (!db_.shortlistVocabulary())
                (void)buildShortlistIndex(db_, sp);
            searcher_ = ShortlistSearcher::open(db_, sp, true);
        } catch (const Error&) {
            noIndex_ = true;  // no usable index: every scene is compared, as srs query does
        }
    }
    std::vector<IndexedReference> out;
    if (shortlisted && searcher_) {
        for (const auto& hit : searcher_->search(test, k))
            for (std::size_t i = 0; i < scenes_.size(); ++i)
                if (scenes_[i].id == hit.sceneId) {
                    const auto& s = scenes_[i];
                    out.push_back({int(i), {s.name, s.place, db_.scene(s.id).cell}});
                    break;
                }
        return out;
    }
    if (!all_) {
        std::vector<ReferenceScene> all;
        all.reserve(scenes_.size());
        for (const auto& s : scenes_)
            all.push_back({s.name, s.place, db_.scene(s.id).cell});
        all_ = std::move(all);
    }
    out.reserve(all_->size());
    for (std::size_t i = 0; i < all_->size(); ++i)
        out.push_back({int(i), (*all_)[i]});
    return out;
}

std::string ImportCandidate::verdict() const {
    if (!error.empty())
        return "not encoded: " + error;
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, "G_cand = %.3f, D_t = %.3f, %s = %.3f", trace.gCand,
                  trace.dT, trace.ambiguous ? "D*_min" : "D_min", trace.dMinUsed);
    if (matchesExisting)
        return "matches " + matchedReference +
               (matchedIndex >= 0 ? " (in the database): " : " (earlier in this import): ") +
               "ACCEPT, " + numbers;
    if (trace.pi.empty())
        return "new place (nothing to compare with)";
    return std::string("new place: REJECT, ") + numbers;
}

ImportExaminer::ImportExaminer(const ImportReferences* references, const Parameters& parameters)
    : references_(references), parameters_(parameters) {}

std::vector<ImportCandidate> ImportExaminer::run(
    const std::vector<ImportItem>& items, const JobStep& step,
    const std::function<void(ImportCandidate&)>& each) const {
    std::set<std::string> taken;
    if (references_ != nullptr)
        for (auto& name : references_->sceneNames())
            taken.insert(std::move(name));
    std::vector<ImportCandidate> out;
    // Each item is compared with the database's references, then with the candidates of
    // this import that are to be added so far.
    std::vector<ReferenceScene> candidateReferences;
    std::vector<int> candidateOfReference;  // per candidate reference: its index in out
    const int total = int(items.size());
    for (int i = 0; i < total; ++i) {
        const ImportItem& item = items[std::size_t(i)];
        if (step && !step(i, total, item.name))
            return out;
        ImportCandidate c;
        c.item = item;
        c.name = item.name.empty() ? std::string("scene") : item.name;
        for (int k = 2; taken.count(c.name); ++k)
            c.name =
                (item.name.empty() ? std::string("scene") : item.name) + "-" + std::to_string(k);
        taken.insert(c.name);
        try {
            c.scene = encodeNewScene(c.name, item.place.empty() ? c.name : item.place, item.frames,
                                     item.tags, parameters_);
        } catch (const std::exception& e) {
            c.error = e.what();
            c.add = false;
            if (each)
                each(c);
            out.push_back(std::move(c));
            continue;
        }
        std::vector<ReferenceScene> references;
        std::vector<int> databaseIndexOf;  // per database reference compared: its scene index
        if (references_ != nullptr)
            for (auto& r : references_->referencesFor(c.scene.cell, parameters_)) {
                databaseIndexOf.push_back(r.index);
                references.push_back(std::move(r.scene));
            }
        const std::size_t databaseReferences = references.size();
        references.insert(references.end(), candidateReferences.begin(), candidateReferences.end());
        if (!references.empty()) {
            QueryResult q = queryScene(c.scene.cell, references, parameters_, Variant{}, 0);
            if (const auto* m = q.trace.match()) {
                c.matchesExisting = true;
                c.matchedReference = m->referenceId;
                // Π_s is in the order of `references`: the database's, then the candidates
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
        if (c.add && c.error.empty()) {  // the later items are compared with it too
            candidateReferences.push_back({c.name, c.scene.place, c.scene.cell});
            candidateOfReference.push_back(int(out.size()));
        }
        out.push_back(std::move(c));
    }
    if (step)
        (void)step(total, total, {});
    return out;
}

ImportCommitter::ImportCommitter(std::filesystem::path database) : database_(std::move(database)) {}

std::int64_t ImportCommitter::add(const ImportCandidate& candidate) {
    if (!candidate.error.empty())
        throwBadInput(candidate.name + ": not encoded, so not added (" + candidate.error + ")");
    if (!open_)
        open_.emplace(ReferenceDatabase::open(database_));
    return open_->addScene(candidate.scene);  // one transaction
}

std::vector<std::int64_t> ImportCommitter::run(
    const std::vector<ImportCandidate>& candidates, const JobStep& step,
    const std::function<void(const std::string&, std::int64_t)>& committed) const {
    auto db = ReferenceDatabase::open(database_);
    int total = 0;
    for (const auto& c : candidates)
        total += c.add && c.error.empty() ? 1 : 0;
    std::vector<std::int64_t> ids;
    for (const auto& c : candidates) {
        if (!c.add || !c.error.empty())
            continue;
        if (step && !step(int(ids.size()), total, c.name))
            return ids;
        const std::int64_t id = db.addScene(c.scene);  // one transaction
        ids.push_back(id);
        if (committed)
            committed(c.name, id);
    }
    return ids;
}

}  // namespace srs
