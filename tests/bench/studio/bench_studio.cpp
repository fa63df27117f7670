// The studio at scale (issue 18, docs/scale.md "The studio at scale"): a database of
// 1,000 and 10,000 scenes opened as the studio opens it, read again after an edit (the
// whole database against the changed row only), and searched and filtered in the
// Database tab (CurationView, the model and its filter proxy, offscreen).
//
// The databases are made once per size in a temporary folder: one encoded photo
// (opencv-doc's box.png) stored N times under other names, places, tags and notes, so
// the rows and cells are real and the listing reads what a real database holds.
// Run: build/release/tests/bench/bench_studio --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QTemporaryDir>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include "curation_view.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "studio_database.hpp"

namespace {

namespace fs = std::filesystem;

/// A database of `n` scenes (made on first use, kept for the run), or empty when the
/// samples are absent.
QString databaseOf(int n) {
    static QTemporaryDir dir;
    static std::map<int, QString> made;
    if (const auto it = made.find(n); it != made.end())
        return it->second;
    const fs::path box = fs::path(SRS_OPENCV_SAMPLES) / "box.png";
    if (!fs::exists(box))
        return {};
    static const srs::NewScene prototype =
        srs::encodeNewScene("box", "box", {box}, {}, srs::Parameters{});
    const QString path = dir.filePath(QStringLiteral("scenes-%1.srsdb").arg(n));
    auto db = srs::ReferenceDatabase::create(path.toStdString());
    std::vector<srs::NewScene> scenes;
    for (int i = 0; i < n; ++i) {
        srs::NewScene s = prototype;
        s.name = "scene-" + std::to_string(i);
        s.place = "place-" + std::to_string(i % 500);
        s.tags = {"tag" + std::to_string(i % 7)};
        s.notes = "view " + std::to_string(i) + " of the corridor";
        scenes.push_back(std::move(s));
    }
    (void)db.addScenes(scenes);
    return made.emplace(n, path).first->second;
}

bool haveDatabase(benchmark::State& state, const QString& path) {
    if (path.isEmpty())
        state.SkipWithError("box.png not found (opencv-doc samples)");
    return !path.isEmpty();
}

/// Opening: the summaries read, nothing else (StudioDatabase's constructor).
void BM_OpenDatabase(benchmark::State& state) {
    const QString path = databaseOf(static_cast<int>(state.range(0)));
    if (!haveDatabase(state, path))
        return;
    for (auto _ : state) {
        const srs::studio::StudioDatabase db(path);
        benchmark::DoNotOptimize(db.scenes.data());
    }
    state.counters["scenes"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_OpenDatabase)->ArgName("scenes")->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

/// After one rename: the whole database read again (mode 0, what an edit cost before)
/// against the changed row only (mode 1, StudioDatabase's incremental update).
void BM_ReadAgainAfterAnEdit(benchmark::State& state) {
    const QString path = databaseOf(static_cast<int>(state.range(0)));
    if (!haveDatabase(state, path))
        return;
    auto writer = srs::ReferenceDatabase::open(path.toStdString());
    auto current = std::make_shared<const srs::studio::StudioDatabase>(path);
    const std::int64_t id = current->scenes[current->scenes.size() / 2].id;
    int edit = 0;
    for (auto _ : state) {
        state.PauseTiming();
        writer.renameScene(id, "renamed-" + std::to_string(edit++));
        state.ResumeTiming();
        current = state.range(1) == 0 ? std::make_shared<const srs::studio::StudioDatabase>(path)
                                      : std::make_shared<const srs::studio::StudioDatabase>(
                                            *current, std::vector<std::int64_t>{id});
        benchmark::DoNotOptimize(current->scenes.data());
    }
    state.counters["scenes"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_ReadAgainAfterAnEdit)
    ->ArgNames({"scenes", "incremental"})
    ->ArgsProduct({{1000, 10000}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

/// The Database tab: handing it a database (its model rebuilt), then a search text and a
/// tag filter, each time to another value so that the proxy filters every row again.
void BM_DatabaseTab(benchmark::State& state) {
    const QString path = databaseOf(static_cast<int>(state.range(0)));
    if (!haveDatabase(state, path))
        return;
    const auto db = std::make_shared<const srs::studio::StudioDatabase>(path);
    srs::studio::CurationView view;
    view.resize(1200, 800);
    if (state.range(1) != 0)
        view.setDatabase(db);  // the database the searches run on
    int visible = 0, turn = 0;
    for (auto _ : state) {
        switch (state.range(1)) {
            case 0:  // setDatabase: what every reload hands the view
                view.setDatabase(db);
                break;
            case 1:  // typing in the search field: "view 1" then "place-42"
                view.setSearchText(turn++ % 2 ? QStringLiteral("place-42")
                                              : QStringLiteral("view 1"));
                break;
            default:  // the tag filter
                view.setTagFilter(turn++ % 2 ? QStringLiteral("tag3") : QStringLiteral("tag5"));
                break;
        }
        visible = view.visibleCount();
        benchmark::DoNotOptimize(visible);
    }
    state.counters["scenes"] = static_cast<double>(state.range(0));
    state.counters["visible"] = visible;
}
BENCHMARK(BM_DatabaseTab)
    ->ArgNames({"scenes", "what"})
    ->ArgsProduct({{1000, 10000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    if (!std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 0);
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
