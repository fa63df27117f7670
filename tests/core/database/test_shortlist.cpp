// The shortlist index (issue 18): VLAD vectors checked by hand, the exact index
// against a brute-force ranking, the index stored with the database and kept
// up to date in the scenes' own transactions, stale and damaged vectors
// recomputed, and a shortlisted query equal to the exhaustive one when K holds
// the matching reference.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>
#include <thread>

#include "../../support/scratch_folder.hpp"
#include "srs/database/distractors.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/shortlist.hpp"
#include "srs/database/shortlist_index.hpp"
#include "srs/database/vlad_vocabulary.hpp"
#include "srs/error.hpp"

namespace fs = std::filesystem;

namespace {

// This program's own folder, removed at exit.
const fs::path& scratchFolder() {
    static const srs::testing::ScratchFolder folder("srs-shortlist-");
    return folder.path();
}

fs::path tempFile(const std::string& name) {
    const auto file = scratchFolder() / name;
    for (const char* suffix : {"", "-wal", "-shm"})
        fs::remove(file.string() + suffix);
    return file;
}

cv::Mat unitRow(std::initializer_list<std::pair<int, float>> entries) {
    cv::Mat r = cv::Mat::zeros(1, 64, CV_32F);
    for (const auto& [d, v] : entries)
        r.at<float>(0, d) = v;
    return r;
}

/// A cell whose V channel holds `rows` (N x 64) at random positions.
srs::SceneCell cellOf(const cv::Mat& rows, std::uint64_t seed = 1) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    srs::SceneCell cell;
    cell.frameSize = {640, 480};
    cell.hasDepth = false;
    cell.parametersHash = 42;
    auto& v = cell.channel(srs::Channel::V);
    v.descriptors = rows.clone();
    for (int i = 0; i < rows.rows; ++i)
        v.keypoints.push_back({u(rng) * 640, u(rng) * 480, 0, 2, 100, 0, 1});
    return cell;
}

/// `n` random unit descriptors around `centre` (a "place"): the same place gives
/// similar descriptor sets, another place a different one.
cv::Mat placeDescriptors(int place, int n, std::uint64_t seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(place) * 1000003u + seed);
    std::mt19937_64 placeRng(static_cast<std::uint64_t>(place));
    std::normal_distribution<float> g(0.0f, 1.0f);
    cv::Mat centres(8, 64, CV_32F);  // the place's eight "objects"
    for (int r = 0; r < centres.rows; ++r)
        for (int d = 0; d < 64; ++d)
            centres.at<float>(r, d) = g(placeRng);
    cv::Mat out(n, 64, CV_32F);
    for (int i = 0; i < n; ++i) {
        const int object = static_cast<int>(rng() % 8);
        for (int d = 0; d < 64; ++d)
            out.at<float>(i, d) = centres.at<float>(object, d) + 0.3f * g(rng);
        cv::normalize(out.row(i), out.row(i));
    }
    return out;
}

srs::NewScene newScene(const std::string& name, const srs::SceneCell& cell) {
    srs::NewScene s;
    s.name = name;
    s.parametersJson = "{}";
    s.cell = cell;
    return s;
}

}  // namespace

TEST(VladVocabulary, VectorByHand) {
    // words e0 and e1; descriptors 0.8 e0 + 0.6 e2 (word 0) and e1 + 0.5 e3, e1 - 0.5 e3 (word 1):
    // residuals (-0.2 e0 + 0.6 e2) and (0.5 e3) + (-0.5 e3) = 0, so word 1 is empty after
    // summing; intra-normalised word 0 = (-0.2, 0.6)/sqrt(0.4), then the whole vector is unit.
    cv::Mat words;
    words.push_back(unitRow({{0, 1.0f}}));
    words.push_back(unitRow({{1, 1.0f}}));
    const srs::VladVocabulary vocabulary(words);
    cv::Mat rows;
    rows.push_back(unitRow({{0, 0.8f}, {2, 0.6f}}));
    rows.push_back(unitRow({{1, 1.0f}, {3, 0.5f}}));
    rows.push_back(unitRow({{1, 1.0f}, {3, -0.5f}}));
    const auto v = vocabulary.describe(cellOf(rows));
    ASSERT_EQ(v.size(), 128u);
    const float n = std::sqrt(0.04f + 0.36f);
    EXPECT_NEAR(v[0], -0.2f / n, 1e-6);
    EXPECT_NEAR(v[2], 0.6f / n, 1e-6);
    for (std::size_t i = 64; i < 128; ++i)
        EXPECT_EQ(v[i], 0.0f) << i;
    // two non-empty words: each intra-normalised, the whole divided by sqrt(2)
    rows.push_back(unitRow({{1, 0.9f}, {4, 0.4f}}));
    const auto w = vocabulary.describe(cellOf(rows));
    const float m = std::sqrt(0.01f + 0.16f);  // word 1: (-0.1 e1 + 0.4 e4)
    EXPECT_NEAR(w[0], -0.2f / n / std::sqrt(2.0f), 1e-6);
    EXPECT_NEAR(w[64 + 1], -0.1f / m / std::sqrt(2.0f), 1e-6);
    EXPECT_NEAR(w[64 + 4], 0.4f / m / std::sqrt(2.0f), 1e-6);
    // a cell without keypoints: the zero vector
    const auto z = vocabulary.describe(srs::SceneCell{});
    EXPECT_TRUE(std::all_of(z.begin(), z.end(), [](float x) { return x == 0.0f; }));
}

TEST(VladVocabulary, TrainingIsDeterministicAndSerialisationRoundTrips) {
    std::vector<srs::SceneCell> cells;
    for (int p = 0; p < 6; ++p)
        cells.push_back(cellOf(placeDescriptors(p, 120, 1)));
    std::vector<const srs::SceneCell*> pointers;
    for (const auto& c : cells)
        pointers.push_back(&c);
    srs::ShortlistParameters parameters;
    parameters.vocabularySize = 16;
    const auto a = srs::VladVocabulary::train(pointers, parameters);
    const auto b = srs::VladVocabulary::train(pointers, parameters);
    EXPECT_EQ(a.hash(), b.hash());
    EXPECT_EQ(a.words(), 16);
    const auto back = srs::VladVocabulary::deserialise(a.serialise(), "test");
    EXPECT_EQ(back.hash(), a.hash());
    EXPECT_EQ(cv::norm(back.centres(), a.centres(), cv::NORM_INF), 0.0);
    // a damaged blob is named, never read as words
    std::string damaged = a.serialise();
    damaged.resize(damaged.size() - 4);
    EXPECT_THROW((void)srs::VladVocabulary::deserialise(damaged, "test"), srs::Error);
    std::string foreign = a.serialise();
    foreign[4] = 9;  // another format version
    try {
        (void)srs::VladVocabulary::deserialise(foreign, "x.srsdb");
        FAIL();
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("format 9"), std::string::npos) << e.what();
    }
    // fewer descriptors than words: a clear error
    parameters.vocabularySize = 1000;
    EXPECT_THROW((void)srs::VladVocabulary::train(pointers, parameters), srs::Error);
}

TEST(ExactInnerProductIndex, SameRankingAsBruteForceWithAddsRemovesAndTies) {
    std::mt19937_64 rng(3);
    std::normal_distribution<float> g(0.0f, 1.0f);
    srs::ExactInnerProductIndex index(16);
    std::map<std::int64_t, std::vector<float>> truth;
    for (std::int64_t id = 1; id <= 300; ++id) {
        std::vector<float> v(16);
        for (auto& x : v)
            x = std::round(g(rng) * 4) / 4;  // coarse values: ties happen
        index.add(id, v);
        truth[id] = v;
    }
    for (std::int64_t id = 5; id <= 300; id += 7) {  // remove some, replace others
        index.remove(id);
        truth.erase(id);
    }
    index.remove(100000);  // absent: nothing happens
    for (std::int64_t id = 3; id <= 300; id += 11)
        if (truth.count(id)) {
            std::vector<float> v(16, 0.25f);
            index.add(id, v);
            truth[id] = v;
        }
    ASSERT_EQ(index.size(), truth.size());
    for (int q = 0; q < 20; ++q) {
        std::vector<float> query(16);
        for (auto& x : query)
            x = std::round(g(rng) * 4) / 4;
        std::vector<srs::ShortlistHit> brute;
        for (const auto& [id, v] : truth)
            brute.push_back({id, std::inner_product(v.begin(), v.end(), query.begin(), 0.0f)});
        std::sort(brute.begin(), brute.end(), [](const auto& a, const auto& b) {
            return a.score != b.score ? a.score > b.score : a.sceneId < b.sceneId;
        });
        const auto hits = index.search(query, 25);
        ASSERT_EQ(hits.size(), 25u);
        for (std::size_t i = 0; i < hits.size(); ++i) {
            EXPECT_EQ(hits[i].sceneId, brute[i].sceneId) << "query " << q << " rank " << i;
            EXPECT_NEAR(hits[i].score, brute[i].score, 1e-5);
        }
    }
    EXPECT_THROW((void)index.search(std::vector<float>(3), 1), srs::Error);
}

TEST(DatabaseShortlist, StoredWithTheScenesAndKeptUpToDate) {
    const auto file = tempFile("kept.srsdb");
    auto db = srs::ReferenceDatabase::create(file);
    EXPECT_EQ(db.schemaVersion(), srs::kDatabaseSchemaVersion);
    for (int p = 0; p < 8; ++p)
        db.addScene(newScene("place" + std::to_string(p), cellOf(placeDescriptors(p, 150, 1))));
    EXPECT_FALSE(db.shortlistVocabulary());
    srs::ShortlistParameters parameters;
    parameters.vocabularySize = 16;
    const auto report = srs::buildShortlistIndex(db, parameters, 2);
    EXPECT_EQ(report.scenes, 8u);
    EXPECT_EQ(report.trainedOn, 8u);
    auto searcher = srs::ShortlistSearcher::open(db, parameters, true);
    EXPECT_EQ(searcher.index().size(), 8u);
    // another snapshot of place 3 finds place 3 first
    const auto revisit = cellOf(placeDescriptors(3, 150, 99));
    EXPECT_EQ(searcher.search(revisit, 1).at(0).sceneId, *db.findScene("place3"));
    // a scene added now gets its vector in its own transaction; a removed one loses it
    const auto id = db.addScene(newScene("place9", cellOf(placeDescriptors(9, 150, 1))));
    db.removeScene(*db.findScene("place0"));
    const auto vocabulary = *db.shortlistVocabulary();
    auto stored = db.shortlistVectors(vocabulary);
    EXPECT_EQ(stored.ids.size(), 8u);
    EXPECT_TRUE(stored.stale.empty());
    EXPECT_NE(std::find(stored.ids.begin(), stored.ids.end(), id), stored.ids.end());
    // re-encoding replaces the vector
    db.updateEncoding(id, cellOf(placeDescriptors(3, 150, 5)), "{}");
    searcher = srs::ShortlistSearcher::open(db, parameters, true);
    const auto top2 = searcher.search(revisit, 2);
    std::vector<std::int64_t> ids = {top2[0].sceneId, top2[1].sceneId};
    std::sort(ids.begin(), ids.end());
    std::vector<std::int64_t> expected = {*db.findScene("place3"), id};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(ids, expected);
    // another vocabulary size in the parameters: refused by name, not silently used
    srs::ShortlistParameters other = parameters;
    other.vocabularySize = 8;
    try {
        (void)srs::ShortlistSearcher::open(db, other, true);
        FAIL();
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("16 words"), std::string::npos) << e.what();
    }
}

// Issue 18: an index copied in from another database is never trusted. B's scenes have the
// same ids, names, creation second, parameters and keypoint counts as A's, but other cells;
// A's vocabulary and vectors copied into B (as a tool merging files might) are all
// recomputed from B's own cells, and a search then finds B's scenes, not A's.
TEST(DatabaseShortlist, AnIndexCopiedFromAnotherDatabaseIsRecomputed) {
    const auto fileA = tempFile("foreign_a.srsdb");
    const auto fileB = tempFile("foreign_b.srsdb");
    srs::ShortlistParameters parameters;
    parameters.vocabularySize = 16;
    for (const auto& [file, offset] : {std::pair{fileA, 0}, std::pair{fileB, 40}}) {
        auto db = srs::ReferenceDatabase::create(file);
        for (int p = 0; p < 6; ++p)
            db.addScene(newScene("place" + std::to_string(p),
                                 cellOf(placeDescriptors(p + offset, 150, 1))));
        (void)srs::buildShortlistIndex(db, parameters, 1);
    }
    {
        auto b = srs::ReferenceDatabase::open(fileB);
        EXPECT_TRUE(b.shortlistVectors(*b.shortlistVocabulary()).stale.empty());
    }
    {  // A's index into B
        sqlite3* raw = nullptr;
        ASSERT_EQ(sqlite3_open(fileB.c_str(), &raw), SQLITE_OK);
        const std::string sql = "ATTACH '" + fileA.string() +
                                "' AS a; DELETE FROM shortlist_vectors; DELETE FROM "
                                "shortlist_vocabulary; INSERT INTO shortlist_vocabulary SELECT * "
                                "FROM a.shortlist_vocabulary; INSERT INTO shortlist_vectors "
                                "SELECT * FROM a.shortlist_vectors; DETACH a;";
        ASSERT_EQ(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
        sqlite3_close(raw);
    }
    auto b = srs::ReferenceDatabase::open(fileB);
    const auto vocabulary = *b.shortlistVocabulary();
    EXPECT_EQ(b.shortlistVectors(vocabulary).stale.size(), 6u);  // every copied vector
    std::vector<std::string> notes;
    const auto searcher = srs::ShortlistSearcher::open(b, parameters, true, 1, &notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("6 scene(s)"), std::string::npos) << notes[0];
    EXPECT_TRUE(b.shortlistVectors(vocabulary).stale.empty());  // stored back, keyed to B
    // a revisit of B's place 3 is found as B's place 3
    const auto revisit = cellOf(placeDescriptors(3 + 40, 150, 7));
    EXPECT_EQ(searcher.search(revisit, 1).at(0).sceneId, *b.findScene("place3"));
}

TEST(DatabaseShortlist, StaleAndDamagedVectorsAreRecomputedNeverTrusted) {
    const auto file = tempFile("stale.srsdb");
    srs::ShortlistParameters parameters;
    parameters.vocabularySize = 16;
    std::int64_t damagedId = 0, missingId = 0;
    {
        auto db = srs::ReferenceDatabase::create(file);
        for (int p = 0; p < 6; ++p)
            db.addScene(newScene("place" + std::to_string(p), cellOf(placeDescriptors(p, 150, 1))));
        (void)srs::buildShortlistIndex(db, parameters, 1);
        damagedId = *db.findScene("place1");
        missingId = *db.findScene("place2");
    }
    {  // tamper: a truncated vector, a missing one (as after an older srs added the scene)
        sqlite3* raw = nullptr;
        ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
        const std::string sql =
            "UPDATE shortlist_vectors SET vector = x'0000' WHERE scene_id = " +
            std::to_string(damagedId) +
            "; DELETE FROM shortlist_vectors WHERE scene_id = " + std::to_string(missingId);
        ASSERT_EQ(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
        sqlite3_close(raw);
    }
    auto db = srs::ReferenceDatabase::open(file);
    const auto vocabulary = *db.shortlistVocabulary();
    const auto before = db.shortlistVectors(vocabulary);
    EXPECT_EQ(before.ids.size(), 4u);
    EXPECT_EQ(before.stale, (std::vector<std::int64_t>{damagedId, missingId}));
    std::vector<std::string> notes;
    const auto searcher = srs::ShortlistSearcher::open(db, parameters, true, 1, &notes);
    EXPECT_EQ(searcher.index().size(), 6u);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("2 scene(s)"), std::string::npos) << notes[0];
    EXPECT_TRUE(db.shortlistVectors(vocabulary).stale.empty());  // stored back
    // the recomputed vector is the one a fresh description gives
    const auto revisit = cellOf(placeDescriptors(1, 150, 7));
    EXPECT_EQ(searcher.search(revisit, 1).at(0).sceneId, damagedId);
    {  // a damaged vocabulary: refused by name; a rebuild replaces it
        sqlite3* raw = nullptr;
        ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
        ASSERT_EQ(sqlite3_exec(raw, "UPDATE shortlist_vocabulary SET vocabulary = x'00'", nullptr,
                               nullptr, nullptr),
                  SQLITE_OK);
        sqlite3_close(raw);
    }
    auto reopened = srs::ReferenceDatabase::open(file);
    EXPECT_THROW((void)reopened.shortlistVocabulary(), srs::Error);
    // scenes can still be added (the damaged index never blocks a scene)
    reopened.addScene(newScene("place7", cellOf(placeDescriptors(7, 150, 1))));
    (void)srs::buildShortlistIndex(reopened, parameters, 1);
    EXPECT_EQ(srs::ShortlistSearcher::open(reopened, parameters, true).index().size(), 7u);
}

TEST(DatabaseShortlist, ShortlistedQueryDecidesAsTheExhaustiveOne) {
    const auto file = tempFile("query.srsdb");
    auto db = srs::ReferenceDatabase::create(file);
    for (int p = 0; p < 12; ++p)
        db.addScene(newScene("place" + std::to_string(p), cellOf(placeDescriptors(p, 150, 1), p)));
    srs::Parameters parameters;
    parameters.shortlist.vocabularySize = 16;
    parameters.shortlist.k = 4;
    parameters.shortlist.exhaustiveBelow = 100;
    const auto test = cellOf(placeDescriptors(5, 150, 1), 5);  // the same descriptors as place5
    const srs::Variant variant = srs::variantFromName("srs");
    // Auto below exhaustive_below: every reference, no index built
    const auto small =
        srs::queryDatabase(db, test, parameters, variant, 0, 1, srs::SearchMode::Auto, true);
    EXPECT_TRUE(small.exhaustive);
    EXPECT_EQ(small.references.size(), 12u);
    EXPECT_FALSE(db.shortlistVocabulary());
    // Shortlist: the index is built on first use, K references compared
    const auto shortlisted =
        srs::queryDatabase(db, test, parameters, variant, 0, 1, srs::SearchMode::Shortlist, true);
    EXPECT_FALSE(shortlisted.exhaustive);
    EXPECT_EQ(shortlisted.references.size(), 4u);
    EXPECT_EQ(shortlisted.shortlist.size(), 4u);
    EXPECT_TRUE(db.shortlistVocabulary());
    EXPECT_EQ(shortlisted.references.front().id, "place5");
    // the candidate's Π_s row is the same as in the exhaustive query (content-seeded RANSAC)
    ASSERT_TRUE(small.result.trace.candidate && shortlisted.result.trace.candidate);
    const auto& a = small.result.trace.pi[*small.result.trace.candidate];
    const auto& b = shortlisted.result.trace.pi[*shortlisted.result.trace.candidate];
    EXPECT_EQ(a.referenceId, "place5");
    EXPECT_EQ(b.referenceId, "place5");
    EXPECT_EQ(a.matches, b.matches);
    EXPECT_EQ(a.gc, b.gc);
    // Exhaustive is the thesis whatever the size
    const auto forced =
        srs::queryDatabase(db, test, parameters, variant, 0, 1, srs::SearchMode::Exhaustive, true);
    EXPECT_TRUE(forced.exhaustive);
    EXPECT_EQ(forced.references.size(), 12u);
}

// A child rebuilds the index over and over; the parent kills it (SIGKILL) in the
// middle of one. Every rebuild is one transaction, so the database opens and holds
// one whole index: every scene has a valid vector of the stored vocabulary.
TEST(DatabaseShortlist, KillDuringARebuildLeavesAWholeIndex) {
    const auto file = tempFile("kill.srsdb");
    srs::ShortlistParameters parameters;
    parameters.vocabularySize = 16;
    {
        auto db = srs::ReferenceDatabase::create(file);
        for (int p = 0; p < 200; ++p)
            db.addScene(newScene("place" + std::to_string(p),
                                 cellOf(placeDescriptors(p, 150, 1), std::uint64_t(p))));
    }
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        try {
            auto db = srs::ReferenceDatabase::open(file);
            for (int round = 0; round < 100000; ++round) {
                srs::ShortlistParameters p = parameters;
                p.kmeansIterations = 1 + round % 5;  // each rebuild makes another vocabulary
                (void)srs::buildShortlistIndex(db, p, 1);
            }
        } catch (...) {
        }
        ::_exit(0);
    }
    bool built = false;  // wait for a first committed index, then kill inside a later one
    for (int attempt = 0; attempt < 600 && !built; ++attempt) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        sqlite3* raw = nullptr;
        if (sqlite3_open_v2(file.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
            sqlite3_busy_timeout(raw, 1000);
            sqlite3_stmt* s = nullptr;
            if (sqlite3_prepare_v2(raw, "SELECT COUNT(*) FROM shortlist_vocabulary", -1, &s,
                                   nullptr) == SQLITE_OK &&
                sqlite3_step(s) == SQLITE_ROW)
                built = sqlite3_column_int64(s, 0) > 0;
            sqlite3_finalize(s);
        }
        sqlite3_close(raw);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(137));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the rebuilds finished before the kill";
    ASSERT_TRUE(built);

    auto db = srs::ReferenceDatabase::open(file);  // quick_check inside
    const auto vocabulary = db.shortlistVocabulary();
    ASSERT_TRUE(vocabulary);
    const auto stored = db.shortlistVectors(*vocabulary);
    EXPECT_EQ(stored.ids.size(), 200u);
    EXPECT_TRUE(stored.stale.empty());
    // and it answers: a scene's own cell finds that scene first
    const auto searcher = srs::ShortlistSearcher::open(db, parameters, false);
    const auto id = *db.findScene("place17");
    EXPECT_EQ(searcher.search(db.scene(id).cell, 1).at(0).sceneId, id);
}

// Distractor views: the same (sources, seed, index) give the same image bit for bit;
// crops stay within 45-85 % of each side of their source; the recipe names them.
TEST(Distractors, ViewsAreSeededCropsOfTheirSource) {
    std::vector<cv::Mat> sources;
    for (int s = 0; s < 3; ++s) {
        cv::Mat image(240 + 40 * s, 320, CV_8UC3);
        cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
        sources.push_back(image);
    }
    for (std::size_t i = 0; i < 20; ++i) {
        const auto a = srs::distractorView(sources, 7, i);
        const auto b = srs::distractorView(sources, 7, i);
        ASSERT_LT(a.source, sources.size());
        EXPECT_EQ(a.source, b.source);
        EXPECT_EQ(a.recipe, b.recipe);
        EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
        const cv::Mat& src = sources[a.source];
        EXPECT_GE(a.image.cols, int(0.45 * src.cols) - 1);
        EXPECT_LE(a.image.cols, int(0.85 * src.cols) + 1);
        EXPECT_GE(a.image.rows, int(0.45 * src.rows) - 1);
        EXPECT_LE(a.image.rows, int(0.85 * src.rows) + 1);
        EXPECT_NE(a.recipe.find("crop"), std::string::npos);
    }
    // another seed gives other views
    int differ = 0;
    for (std::size_t i = 0; i < 20; ++i)
        differ +=
            srs::distractorView(sources, 7, i).recipe != srs::distractorView(sources, 8, i).recipe;
    EXPECT_GT(differ, 15);
    EXPECT_THROW((void)srs::distractorView({}, 7, 0), srs::Error);
}
