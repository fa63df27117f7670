#pragma once
// Querying a database through its shortlist index (beyond the thesis;
// docs/scale.md). The index keeps a VLAD vector per scene (vlad_vocabulary.hpp)
// in the .srsdb itself; a query scores the test's vector against all of them,
// loads the K best Scene cells only, and runs the thesis's comparison and
// decision on those K rows: Π_s, and so Δ_s and Ξ_s, hold the shortlisted
// references only. Small databases (shortlist.exhaustive_below), K = 0, or
// SearchMode::Exhaustive compare every reference, as the thesis does.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "srs/database/reference_database.hpp"
#include "srs/database/shortlist_index.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"

namespace srs {

using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

struct ShortlistBuildReport {
    std::size_t scenes = 0;       ///< vectors stored
    std::size_t trainedOn = 0;    ///< scenes whose descriptors trained the vocabulary
    std::size_t descriptors = 0;  ///< descriptors it was trained on (at most training_descriptors)
    std::vector<std::string> skipped;  ///< damaged scenes, named (left without a vector)
    double milliseconds = 0;
};

/// Trains a new vocabulary on the database's scenes (evenly spread over them, at
/// most parameters.trainingDescriptors descriptors) and stores it with every
/// scene's vector, in one transaction: a kill leaves the old index or the new one.
ShortlistBuildReport buildShortlistIndex(ReferenceDatabase& db,
                                         const ShortlistParameters& parameters, int threads = 0,
                                         const ProgressCallback& progress = {});

/// The index of a database, resident: the vocabulary and one vector per scene.
class ShortlistSearcher {
  public:
    /// From the stored index. Scenes without a valid vector (added before the
    /// vocabulary, by an older srs, or damaged) get one from their Scene cell,
    /// stored back when `store` is set (named in `notes`). Throws Error(BadInput)
    /// when there is no index or it was made with another vocabulary size than
    /// `parameters` asks for, and Error(Corrupt) for a damaged vocabulary.
    [[nodiscard]] static ShortlistSearcher open(ReferenceDatabase& db,
                                                const ShortlistParameters& parameters, bool store,
                                                int threads = 0,
                                                std::vector<std::string>* notes = nullptr);
    /// From a vocabulary and vectors in memory (benchmarks, tests).
    ShortlistSearcher(VladVocabulary vocabulary, std::unique_ptr<ShortlistIndex> index);

    [[nodiscard]] const VladVocabulary& vocabulary() const { return vocabulary_; }
    [[nodiscard]] const ShortlistIndex& index() const { return *index_; }
    [[nodiscard]] ShortlistIndex& index() { return *index_; }
    /// The k references most similar to the test, best first.
    [[nodiscard]] std::vector<ShortlistHit> search(const SceneCell& test, std::size_t k) const;

  private:
    VladVocabulary vocabulary_;
    std::unique_ptr<ShortlistIndex> index_;
};

enum class SearchMode {
    Auto,        ///< the shortlist from shortlist.exhaustive_below references on
    Exhaustive,  ///< every reference (the thesis)
    Shortlist,   ///< the shortlist whatever the database's size
};

struct DatabaseQueryTiming {
    double indexMs = 0;      ///< opening the index (once per process in the CLI)
    double shortlistMs = 0;  ///< the test's VLAD vector and the search
    double loadMs = 0;       ///< reading the compared Scene cells
    double compareMs = 0;    ///< matching, RANSAC and G_c per compared reference
    double decideMs = 0;     ///< Π_s → Δ_s, Ξ_s, D_t, decision
    double totalMs = 0;
};

struct DatabaseQuery {
    std::vector<ReferenceScene> references;  ///< the compared ones, in Π_s order
    std::vector<std::int64_t> sceneIds;      ///< their database ids
    QueryResult result;
    bool exhaustive = true;
    std::string search;                   ///< how the references were chosen, in words
    std::vector<ShortlistHit> shortlist;  ///< the shortlisted scenes by VLAD score (if any)
    std::size_t databaseScenes = 0;
    std::vector<std::string> notes;    ///< index built, refreshed or refused
    std::vector<std::string> skipped;  ///< damaged scenes left out, named
    DatabaseQueryTiming timing;
};

/// The test against the database: every reference, or the shortlist's K (see the
/// top of this file). With SearchMode::Auto a database without an index gets one
/// built (and stored when `store`); an index that cannot be used is named in
/// notes and the search is exhaustive. `decision` overrides parameters.decision.
[[nodiscard]] DatabaseQuery queryDatabase(ReferenceDatabase& db, const SceneCell& test,
                                          const Parameters& parameters, const Variant& variant,
                                          std::uint64_t seed, int threads, SearchMode mode,
                                          bool store, const DecisionParameters* decision = nullptr);

}  // namespace srs
