// Issue 16: a reference's RANSAC seed follows the reference, not its row. The
// same query against the references in another order, or with unrelated ones
// added and removed, gives every reference the same Π_s row, bit for bit.
#include <gtest/gtest.h>

#include <filesystem>

#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace {

namespace fs = std::filesystem;

TEST(SceneQuerySeeds, ARowDoesNotDependOnTheOtherReferences) {
    const fs::path d = SRS_OPENCV_SAMPLES;
    const char* files[] = {"graf1.png", "box.png", "home.jpg", "building.jpg", "fruits.jpg"};
    for (const char* f : files)
        if (!fs::exists(d / f))
            GTEST_SKIP() << f << " not installed (opencv-doc)";
    srs::Parameters p;
    p.features.threads = 1;
    std::vector<srs::ReferenceScene> all;
    for (const char* f : files)
        all.push_back({f, f, srs::encodeScene(srs::loadSceneCapture(d / f), p).cell});
    const auto test = srs::encodeScene(srs::loadSceneCapture(d / "graf3.png"), p).cell;
    auto rowsOf = [&](const std::vector<srs::ReferenceScene>& refs) {
        std::map<std::string, srs::MatchStatisticRow> rows;
        for (const auto& c : srs::compareWithReferences(test, refs, p, srs::Variant{}, 3, 2))
            rows[c.row.referenceId] = c.row;
        return rows;
    };
    const auto base = rowsOf(all);
    ASSERT_GT(base.at("graf1.png").matches, 20u) << "graf3 must reach RANSAC against graf1";
    // reversed; without box and fruits; with graf1 twice under another name
    std::vector<srs::ReferenceScene> reversed(all.rbegin(), all.rend());
    std::vector<srs::ReferenceScene> fewer = {all[0], all[2], all[3]};
    std::vector<srs::ReferenceScene> more = {{"copy", "copy", all[0].cell}, all[3], all[0]};
    for (const auto* refs : {&reversed, &fewer, &more}) {
        const auto rows = rowsOf(*refs);
        for (const auto& [id, row] : rows) {
            if (id == "copy")
                continue;
            EXPECT_EQ(row.matches, base.at(id).matches) << id;
            EXPECT_EQ(row.gc, base.at(id).gc) << id;  // bit for bit
            EXPECT_EQ(row.nPercent, base.at(id).nPercent) << id;
        }
    }
    // another run seed is another RANSAC draw: at least the seed reaches the matcher
    const auto copy = rowsOf(more);
    EXPECT_EQ(copy.at("copy").gc, base.at("graf1.png").gc);  // same content, same seed
}

}  // namespace
