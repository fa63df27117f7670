#include "srs/database/shortlist.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>

#include "srs/error.hpp"
#include "srs/features/surf.hpp"
#include "srs/parallel_for.hpp"
#include "srs/stage_timer.hpp"

namespace srs {

namespace {

using Clock = std::chrono::steady_clock;

/// The Scene cells of `ids`, read and described by `threads` workers; a damaged
/// scene gets no vector and a sentence in `skipped`.
std::vector<ShortlistVector> describeScenes(const ReferenceDatabase& db,
                                            const VladVocabulary& vocabulary,
                                            const std::vector<std::int64_t>& ids, int threads,
                                            std::vector<std::string>& skipped,
                                            const ProgressCallback& progress) {
    std::vector<std::optional<ShortlistVector>> out(ids.size());
    std::vector<std::string> damage(ids.size());
    std::mutex progressMutex;
    std::size_t done = 0;
    detail::parallelFor(ids.size(), resolveThreadCount(threads), [&](std::size_t i) {
        try {
            const auto record = db.scene(ids[i]);
            out[i] = ShortlistVector{ids[i], vocabulary.describe(record.cell)};
        } catch (const Error& e) {
            if (e.kind() != ErrorKind::Corrupt)
                throw;
            damage[i] = "scene " + std::to_string(ids[i]) +
                        " is damaged and has no shortlist vector: " + e.what();
        }
        if (progress) {
            const std::lock_guard lock(progressMutex);
            progress(++done, ids.size());
        }
    });
    std::vector<ShortlistVector> vectors;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (out[i])
            vectors.push_back(std::move(*out[i]));
        else
            skipped.push_back(damage[i]);
    }
    return vectors;
}

}  // namespace

ShortlistBuildReport buildShortlistIndex(ReferenceDatabase& db,
                                         const ShortlistParameters& parameters, int threads,
                                         const ProgressCallback& progress) {
    const auto start = Clock::now();
    ShortlistBuildReport report;
    const auto summaries = db.listScenes();
    if (summaries.empty())
        throwBadInput(db.path().string() + ": the database holds no scene to index");
    // the training scenes: evenly spread, about trainingDescriptors descriptors in all
    std::size_t total = 0;
    for (const auto& s : summaries)
        total += s.keypoints;
    const std::size_t cap = static_cast<std::size_t>(parameters.trainingDescriptors);
    const std::size_t every = total <= cap ? 1 : total / cap;
    std::vector<std::int64_t> trainingIds, allIds;
    for (std::size_t i = 0; i < summaries.size(); ++i) {
        allIds.push_back(summaries[i].id);
        if (i % every == 0)
            trainingIds.push_back(summaries[i].id);
    }
    std::vector<std::optional<SceneCell>> cells(trainingIds.size());
    detail::parallelFor(trainingIds.size(), resolveThreadCount(threads), [&](std::size_t i) {
        try {
            cells[i] = db.scene(trainingIds[i]).cell;
        } catch (const Error& e) {
            if (e.kind() != ErrorKind::Corrupt)
                throw;  // a damaged scene does not train the vocabulary (named below)
        }
    });
    std::vector<const SceneCell*> training;
    for (const auto& c : cells)
        if (c) {
            training.push_back(&*c);
            for (const auto& m : c->channels)
                report.descriptors += static_cast<std::size_t>(m.descriptors.rows);
        }
    report.descriptors = std::min(report.descriptors, cap);
    report.trainedOn = training.size();
    const VladVocabulary vocabulary = VladVocabulary::train(training, parameters);
    cells.clear();
    const auto vectors = describeScenes(db, vocabulary, allIds, threads, report.skipped, progress);
    db.storeShortlistIndex(vocabulary, report.trainedOn, vectors);
    report.scenes = vectors.size();
    report.milliseconds = millisecondsSince(start);
    return report;
}

ShortlistSearcher::ShortlistSearcher(VladVocabulary vocabulary,
                                     std::unique_ptr<ShortlistIndex> index)
    : vocabulary_(std::move(vocabulary)), index_(std::move(index)) {
    if (!index_ || index_->dimension() != vocabulary_.dimension())
        throwBadInput("shortlist: the index does not fit the vocabulary");
}

ShortlistSearcher ShortlistSearcher::open(ReferenceDatabase& db,
                                          const ShortlistParameters& parameters, bool store,
                                          int threads, std::vector<std::string>* notes) {
    auto vocabulary = db.shortlistVocabulary();
    if (!vocabulary)
        throwBadInput(db.path().string() +
                      ": the database has no shortlist index (srs db index builds it)");
    if (vocabulary->words() != parameters.vocabularySize)
        throwBadInput(db.path().string() + ": its shortlist index has " +
                      std::to_string(vocabulary->words()) +
                      " words, the parameters ask for shortlist.vocabulary_size " +
                      std::to_string(parameters.vocabularySize) +
                      "; it is not used (srs db index --rebuild makes it anew)");
    auto stored = db.shortlistVectors(*vocabulary);
    auto index = std::make_unique<ExactInnerProductIndex>(vocabulary->dimension());
    for (std::size_t i = 0; i < stored.ids.size(); ++i)
        index->add(stored.ids[i],
                   std::span<const float>(stored.data.data() + i * index->dimension(),
                                          index->dimension()));
    if (!stored.stale.empty()) {
        std::vector<std::string> skipped;
        const auto fresh = describeScenes(db, *vocabulary, stored.stale, threads, skipped, {});
        for (const auto& v : fresh)
            index->add(v.sceneId, v.vector);
        std::string note = std::to_string(fresh.size()) +
                           " scene(s) had no valid shortlist vector; made from their Scene cells";
        if (store) {
            try {
                db.storeShortlistVectors(vocabulary->hash(), fresh);
                note += " and stored";
            } catch (const Error& e) {
                note += std::string(" (not stored: ") + e.what() + ")";
            }
        }
        if (notes) {
            notes->push_back(note);
            notes->insert(notes->end(), skipped.begin(), skipped.end());
        }
    }
    return ShortlistSearcher(std::move(*vocabulary), std::move(index));
}

std::vector<ShortlistHit> ShortlistSearcher::search(const SceneCell& test, std::size_t k) const {
    const auto v = vocabulary_.describe(test);
    return index_->search(v, k);
}

DatabaseQuery queryDatabase(ReferenceDatabase& db, const SceneCell& test,
                            const Parameters& parameters, const Variant& variant,
                            std::uint64_t seed, int threads, SearchMode mode, bool store,
                            const DecisionParameters* decision) {
    const auto start = Clock::now();
    DatabaseQuery q;
    q.databaseScenes = db.sceneCount();
    const auto& sp = parameters.shortlist;
    const std::size_t k = static_cast<std::size_t>(sp.k);
    bool useShortlist = false;
    if (mode == SearchMode::Exhaustive)
        q.search = "exhaustive (asked for)";
    else if (k == 0 || k >= q.databaseScenes)
        q.search = "exhaustive (shortlist.k = " + std::to_string(sp.k) + " covers all " +
                   std::to_string(q.databaseScenes) + " references)";
    else if (mode == SearchMode::Auto &&
             q.databaseScenes < static_cast<std::size_t>(sp.exhaustiveBelow))
        q.search = "exhaustive (" + std::to_string(q.databaseScenes) +
                   " references, fewer than shortlist.exhaustive_below = " +
                   std::to_string(sp.exhaustiveBelow) + ")";
    else
        useShortlist = true;

    std::optional<ShortlistSearcher> searcher;
    if (useShortlist) {
        const auto opened = Clock::now();
        try {
            if (!db.shortlistVocabulary() && store) {
                const auto report = buildShortlistIndex(db, sp, threads);
                q.notes.push_back("built the shortlist index: " + std::to_string(report.scenes) +
                                  " scenes, vocabulary trained on " +
                                  std::to_string(report.trainedOn) + " (" +
                                  std::to_string(static_cast<int>(report.milliseconds)) + " ms)");
                q.notes.insert(q.notes.end(), report.skipped.begin(), report.skipped.end());
            }
            searcher = ShortlistSearcher::open(db, sp, store, threads, &q.notes);
        } catch (const Error& e) {
            if (e.kind() != ErrorKind::BadInput && e.kind() != ErrorKind::Corrupt)
                throw;
            q.notes.push_back(std::string("the shortlist index is not used: ") + e.what());
            q.search = "exhaustive (no usable shortlist index)";
        }
        q.timing.indexMs = millisecondsSince(opened);
    }

    auto loadStart = Clock::now();
    if (searcher) {
        const auto t = Clock::now();
        q.shortlist = searcher->search(test, k);
        q.timing.shortlistMs = millisecondsSince(t);
        q.exhaustive = false;
        q.search = "shortlist: the " + std::to_string(q.shortlist.size()) + " of " +
                   std::to_string(q.databaseScenes) +
                   " references with the most similar VLAD vectors (shortlist.k)";
        loadStart = Clock::now();
        for (const auto& hit : q.shortlist) {
            try {
                auto record = db.scene(hit.sceneId);
                q.references.push_back(
                    {record.summary.name, record.summary.place, std::move(record.cell)});
                q.sceneIds.push_back(hit.sceneId);
            } catch (const Error& e) {
                if (e.kind() != ErrorKind::Corrupt)
                    throw;
                q.skipped.push_back("scene " + std::to_string(hit.sceneId) +
                                    " is damaged and left out of the query: " + e.what());
            }
        }
    } else {
        for (const auto& summary : db.listScenes()) {
            try {
                auto record = db.scene(summary.id);
                q.references.push_back({summary.name, summary.place, std::move(record.cell)});
                q.sceneIds.push_back(summary.id);
            } catch (const Error& e) {
                if (e.kind() != ErrorKind::Corrupt)
                    throw;
                q.skipped.push_back("scene " + std::to_string(summary.id) + " (\"" + summary.name +
                                    "\") is damaged and left out of the query: " + e.what());
            }
        }
    }
    q.timing.loadMs = millisecondsSince(loadStart);
    q.result = queryScene(test, q.references, parameters, variant, seed, threads,
                          decision ? *decision : parameters.decision);
    if (!q.exhaustive)  // the decision's tables hold the shortlist: say so where they are shown
        q.result.trace.notes.push_back(q.search + "; Π_s, Δ_s and Ξ_s hold those rows only");
    q.timing.compareMs = q.result.compareMilliseconds;
    q.timing.decideMs = q.result.decideMilliseconds;
    q.timing.totalMs = millisecondsSince(start);
    return q;
}

}  // namespace srs
