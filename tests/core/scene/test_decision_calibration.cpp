// Beyond the thesis (issue 15): the decision's floors calibrated on the
// database's own cross-place comparisons.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/decision_calibration.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/synthetic_view.hpp"

namespace {

namespace fs = std::filesystem;

srs::DecisionCalibration handMade(const std::vector<double>& crossGc,
                                  const std::vector<double>& crossN,
                                  const std::vector<double>& sameGc, std::size_t places) {
    srs::DecisionCalibration c;
    c.places = places;
    c.references = places;
    for (std::size_t i = 0; i < crossGc.size(); ++i)
        c.comparisons.push_back({"a", "b", 1, 2, false, crossGc[i], crossN[i]});
    for (const double g : sameGc)
        c.comparisons.push_back({"a", "a2", 1, 3, true, g, 50.0});
    return c;
}

// Ten cross-place comparisons, G_c 0.001 .. 0.010 and N% 1 .. 10, by hand:
// at a 20 % rate the conformal rank is ⌈11 · 0.8⌉ = 9, so D*_min lies just
// above the 9th smallest G_c (0.009): only 0.010 reaches it; t_% is the 9th
// smallest N% (9): only 10 is above it. At 10 % the rank is ⌈9.9⌉ = 10 and at
// 1 % ⌈10.89⌉ = 11 > 10: the floor lies above the largest.
TEST(DecisionCalibration, FloorsByHandOnTenComparisons) {
    std::vector<double> gc, n;
    for (int i = 1; i <= 10; ++i) {
        gc.push_back(0.001 * i);
        n.push_back(1.0 * i);
    }
    auto c = handMade(gc, n, {0.02, 0.0095, 0.005}, 3);
    srs::setCalibratedFloors(c, 0.20, 6);
    ASSERT_TRUE(c.usable) << c.fallbackReason;
    EXPECT_GT(c.dMinAmbiguous, 0.009);
    EXPECT_LT(c.dMinAmbiguous, 0.009 + 1e-12);
    EXPECT_EQ(c.dMin, c.dMinAmbiguous);
    EXPECT_DOUBLE_EQ(c.tPercent, 9.0);
    EXPECT_EQ(c.crossPlace, 10u);
    EXPECT_EQ(c.crossAtOrAboveDMin, 1u);
    EXPECT_EQ(c.crossAboveTPercent, 1u);
    EXPECT_EQ(c.samePlace, 3u);
    EXPECT_EQ(c.sameAtOrAboveDMin, 2u);  // 0.02 and 0.0095
    srs::setCalibratedFloors(c, 0.10, 6);
    EXPECT_GT(c.dMinAmbiguous, 0.010);
    EXPECT_EQ(c.crossAtOrAboveDMin, 0u);
    // 1 %: the floor lies just above the largest
    srs::setCalibratedFloors(c, 0.01, 6);
    EXPECT_GT(c.dMinAmbiguous, 0.010);
    EXPECT_LT(c.dMinAmbiguous, 0.010 + 1e-12);
    EXPECT_EQ(c.crossAtOrAboveDMin, 0u);
    EXPECT_DOUBLE_EQ(c.tPercent, 10.0);
    // the decision uses them: an ambiguous test (Δ_s empty) with G_cand 0.0095
    // is rejected at 1 % and accepted at 10 %
    srs::MatchStatisticRow row;
    row.referenceId = "r";
    row.nPercent = 5.0;
    row.rho = {0.38, 0.38, 0.0};
    row.tau = {0.38, 0.38, 0.0};
    row.available = {true, true, false};
    const double g = srs::configurationScore(row.nPercent, row.rho, row.tau, row.available);
    ASSERT_NEAR(g, 0.019, 1e-12);  // 5/200 · (0.38 + 0.38)
    srs::DecisionParameters thesis;
    EXPECT_FALSE(srs::decideScene({row}, thesis, srs::Variant{}).accepted());  // < D*_min 0.05
    const auto at10 = srs::calibratedDecisionParameters(thesis, c);            // c is at 1 % now
    EXPECT_TRUE(srs::decideScene({row}, at10, srs::Variant{})
                    .accepted());  // t_% 10: ambiguous, 0.019 >= 0.010+
    // t_% is calibrated only when decision.calibration_floors asks for it
    srs::DecisionParameters both = thesis;
    both.calibrationFloors = srs::DecisionParameters::CalibratedFloors::DMinAndTPercent;
    srs::setCalibratedFloors(c, 0.20, 6);
    EXPECT_DOUBLE_EQ(srs::calibratedDecisionParameters(both, c).tPercent, 9.0);
    EXPECT_DOUBLE_EQ(srs::calibratedDecisionParameters(thesis, c).tPercent, thesis.tPercent);
    EXPECT_EQ(srs::calibratedDecisionParameters(thesis, c).dMin, c.dMin);
    srs::setCalibratedFloors(c, 0.01, 6);
    const auto notes = srs::calibrationNotes(c);
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_NE(notes[0].find("0 of 10 cross-place comparisons"), std::string::npos) << notes[0];
    EXPECT_NE(notes[0].find("just above 0.0100"), std::string::npos) << notes[0];
    EXPECT_NE(notes[0].find("1 of 3 same-place"), std::string::npos) << notes[0];  // 0.02 only
}

// Twelve cross-place comparisons all at G_c 0 (eth3d-dev's four far-apart places):
// the conformal floor would be just above 0, and an ambiguous test whose single
// chance correlation gives G_cand 0.0002 would be accepted. With the minimum floor
// (decision.calibration_min_floor, 0.001 by default) D_min and D*_min are 0.001,
// that test is rejected and one at 0.0467 (a true revisit there) still accepted;
// the note names the minimum and the calibrated value below it. A quantile above
// the minimum is left as it is.
TEST(DecisionCalibration, TheFloorNeverFallsBelowTheMinimum) {
    auto c = handMade(std::vector<double>(12, 0.0), std::vector<double>(12, 0.0), {}, 4);
    srs::setCalibratedFloors(c, 0.01, 6, 0.001);
    ASSERT_TRUE(c.usable);
    EXPECT_TRUE(c.atMinimumFloor);
    EXPECT_EQ(c.dMin, 0.001);
    EXPECT_EQ(c.dMinAmbiguous, 0.001);
    EXPECT_EQ(c.dMinAbove, 0.0);
    srs::DecisionParameters base;
    base.calibrationMinFloor = 0.001;
    const auto p = srs::calibratedDecisionParameters(base, c);
    EXPECT_EQ(p.dMinAmbiguous, 0.001);
    auto ambiguous = [](double g) {  // Δ_s empty (N% below t_%), G_cand = g
        srs::MatchStatisticRow row;
        row.referenceId = "r";
        row.nPercent = 5.0;
        const double rho = g * 200.0 / 5.0 / 2.0;  // G = N%/200 · (ρ_x + ρ_y)
        row.rho = {rho, rho, 0.0};
        row.tau = {rho, rho, 0.0};
        row.available = {true, true, false};
        EXPECT_NEAR(srs::configurationScore(row.nPercent, row.rho, row.tau, row.available), g,
                    1e-12);
        return row;
    };
    EXPECT_FALSE(srs::decideScene({ambiguous(0.0002)}, p, srs::Variant{}).accepted());
    EXPECT_TRUE(srs::decideScene({ambiguous(0.0467)}, p, srs::Variant{}).accepted());
    const auto notes = srs::calibrationNotes(c);
    EXPECT_NE(notes[0].find("D_min = D*_min = 0.0010 (decision.calibration_min_floor"),
              std::string::npos)
        << notes[0];
    EXPECT_NE(notes[0].find("just above 0.0000, is below it"), std::string::npos) << notes[0];
    // without the minimum, the old floor: just above 0
    srs::setCalibratedFloors(c, 0.01, 6, 0.0);
    EXPECT_FALSE(c.atMinimumFloor);
    EXPECT_GT(c.dMin, 0.0);
    EXPECT_LT(c.dMin, 1e-300);
    // a quantile above the minimum stays
    auto high =
        handMade({0.004, 0.005, 0.006, 0.007, 0.008, 0.009}, std::vector<double>(6, 1.0), {}, 3);
    srs::setCalibratedFloors(high, 0.01, 6, 0.001);
    EXPECT_FALSE(high.atMinimumFloor);
    EXPECT_GT(high.dMin, 0.009);
    EXPECT_LT(high.dMin, 0.009 + 1e-12);
}

TEST(DecisionCalibration, FallsBackWithOnePlaceOrTooFewComparisons) {
    auto one = handMade({}, {}, {0.1}, 1);
    srs::setCalibratedFloors(one, 0.01, 6);
    EXPECT_FALSE(one.usable);
    EXPECT_NE(one.fallbackReason.find("1 place"), std::string::npos);
    const srs::DecisionParameters thesis;
    const auto p = srs::calibratedDecisionParameters(thesis, one);
    EXPECT_EQ(p.dMinAmbiguous, thesis.dMinAmbiguous);
    EXPECT_EQ(p.tPercent, thesis.tPercent);
    EXPECT_NE(srs::calibrationNotes(one)[0].find("fixed floors"), std::string::npos);
    auto few = handMade({0.01, 0.02}, {1, 2}, {}, 2);
    srs::setCalibratedFloors(few, 0.01, 6);
    EXPECT_FALSE(few.usable);
    EXPECT_NE(few.fallbackReason.find("2 cross-place comparisons"), std::string::npos);
}

srs::ReferenceScene encoded(const char* file, const std::string& id, const std::string& place,
                            const srs::Parameters& p) {
    const auto capture = srs::loadSceneCapture(fs::path(SRS_OPENCV_SAMPLES) / file);
    return {id, place, srs::encodeScene(capture, p).cell};
}

// Four real photos, graf1 and graf3 of one place: 10 cross-place and 2
// same-place comparisons, each equal to compareScenes of that pair with the
// pair's own seed; reordering the references or adding one changes none of
// them, and the added scene's pairs are the only new comparisons.
TEST(DecisionCalibration, RealPhotosComparisonsAreThePairsOwnAndReused) {
    for (const char* f : {"graf1.png", "graf3.png", "box.png", "home.jpg", "building.jpg"})
        if (!fs::exists(fs::path(SRS_OPENCV_SAMPLES) / f))
            GTEST_SKIP() << f << " not installed (opencv-doc)";
    srs::Parameters p;
    p.features.threads = 1;
    std::vector<srs::ReferenceScene> refs = {
        encoded("graf1.png", "graf1", "graf", p), encoded("graf3.png", "graf3", "graf", p),
        encoded("box.png", "box", "box", p), encoded("home.jpg", "home", "home", p)};
    const auto c = srs::calibrateDecision(refs, p, 2);
    EXPECT_EQ(c.places, 3u);
    EXPECT_EQ(c.crossPlace, 10u);  // 4·3 ordered pairs minus the 2 within graf
    EXPECT_EQ(c.samePlace, 2u);
    EXPECT_EQ(c.reused, 0u);
    const srs::Variant all;
    for (const auto& x : c.comparisons) {
        const auto a =
            std::find_if(refs.begin(), refs.end(), [&](auto& r) { return r.id == x.test; });
        const auto b =
            std::find_if(refs.begin(), refs.end(), [&](auto& r) { return r.id == x.reference; });
        ASSERT_NE(a, refs.end());
        ASSERT_NE(b, refs.end());
        EXPECT_EQ(x.samePlace, a->place == b->place);
        double best = -1;
        // the seed is the pair's: of the comparison repeated with any seed, one equals it
        const auto again = srs::calibrateDecision({*a, *b}, p, 1);
        for (const auto& y : again.comparisons)
            if (y.test == x.test && y.reference == x.reference)
                best = y.gc;
        EXPECT_EQ(best, x.gc) << x.test << " vs " << x.reference;
    }
    // graf3 is a view of graf1: it scores above every cross-place comparison
    double graf = 0, cross = 0;
    for (const auto& x : c.comparisons)
        (x.samePlace ? graf : cross) = std::max(x.samePlace ? graf : cross, x.gc);
    EXPECT_GT(graf, cross);
    // reordered: the same comparisons
    std::vector<srs::ReferenceScene> reversed(refs.rbegin(), refs.rend());
    const auto r = srs::calibrateDecision(reversed, p, 1);
    for (const auto& x : c.comparisons) {
        const auto y = std::find_if(r.comparisons.begin(), r.comparisons.end(), [&](auto& z) {
            return z.test == x.test && z.reference == x.reference;
        });
        ASSERT_NE(y, r.comparisons.end());
        EXPECT_EQ(y->gc, x.gc);
    }
    // one scene added: only its 8 pairs are new, through a JSON round trip
    const auto stored = srs::calibrationFromJson(srs::calibrationToJson(c), "mem");
    refs.push_back(encoded("building.jpg", "building", "building", p));
    const auto grown = srs::calibrateDecision(refs, p, 2, &stored);
    EXPECT_EQ(grown.comparisons.size(), 20u);
    EXPECT_EQ(grown.reused, 12u);
    // other parameters: nothing is reused
    srs::Parameters other = p;
    other.features.dRatio = 0.7;
    const auto fresh = srs::calibrateDecision(refs, other, 2, &stored);
    EXPECT_EQ(fresh.reused, 0u);
    // references one apart in the database's order taken as neighbours along a route:
    // of the 18 cross-place pairs, graf3-box, box-home and home-building both ways (6) go;
    // graf1-graf3 stays a same-place pair; the others are grown's, reused
    srs::Parameters route = p;
    route.decision.calibrationNeighbourGap = 1;
    const auto grownStored = srs::calibrationFromJson(srs::calibrationToJson(grown), "mem");
    const auto alongRoute = srs::calibrateDecision(refs, route, 2, &grownStored);
    EXPECT_EQ(grown.crossPlace, 18u);
    EXPECT_EQ(alongRoute.crossPlace, 12u);
    EXPECT_EQ(alongRoute.samePlace, 2u);
    EXPECT_EQ(alongRoute.reused, 14u);
    for (const auto& x : alongRoute.comparisons) {
        const auto index = [&](const std::string& id) {
            return std::find_if(refs.begin(), refs.end(), [&](auto& s) { return s.id == id; }) -
                   refs.begin();
        };
        EXPECT_TRUE(x.samePlace || std::abs(index(x.test) - index(x.reference)) >= 2)
            << x.test << " vs " << x.reference;
    }
    EXPECT_NE(srs::calibrationNotes(alongRoute)[0].find(
                  "references at most 1 apart in its order left out as neighbours"),
              std::string::npos)
        << srs::calibrationNotes(alongRoute)[0];
    // a query with parameters other than the calibration's is refused
    EXPECT_THROW((void)srs::queryCalibrated(
                     refs[0].cell, refs,
                     [&] {
                         auto q = other;
                         q.decision.calibrated = true;
                         return q;
                     }(),
                     all, 0, c),
                 srs::Error);
}

TEST(DecisionCalibration, MalformedJsonIsNamed) {
    try {
        (void)srs::calibrationFromJson("{\"version\": 1, \"parameters_hash\": \"zz\"}", "db.srsdb");
        FAIL() << "accepted";
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("db.srsdb"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("parameters_hash"), std::string::npos);
    }
    EXPECT_THROW((void)srs::calibrationFromJson("[1,2]", "x"), srs::Error);
    EXPECT_THROW((void)srs::calibrationFromJson("not json", "x"), srs::Error);
}

}  // namespace

namespace {

// A synthetic view is a function of (frames, seed, index) only: the same bits twice, other
// bits for another index or seed; it keeps the frame's size and type, a pair's f2, and a
// grey frame grey; its recipe names every perturbation.
TEST(SyntheticView, IsDeterministicAndKeepsTheFrame) {
    const fs::path file = fs::path(SRS_OPENCV_SAMPLES) / "graf1.png";
    if (!fs::exists(file))
        GTEST_SKIP() << "graf1.png not installed (opencv-doc)";
    const srs::SceneCapture graf = srs::loadSceneCapture(file, file);  // a pair of equal frames
    const auto a = srs::syntheticView(graf, 42, 0);
    const auto b = srs::syntheticView(graf, 42, 0);
    EXPECT_EQ(cv::norm(a.capture.f1, b.capture.f1, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(a.capture.f2, b.capture.f2, cv::NORM_INF), 0.0);
    EXPECT_EQ(a.recipe, b.recipe);
    EXPECT_GT(cv::norm(a.capture.f1, srs::syntheticView(graf, 42, 1).capture.f1, cv::NORM_L1), 0.0);
    EXPECT_GT(cv::norm(a.capture.f1, srs::syntheticView(graf, 43, 0).capture.f1, cv::NORM_L1), 0.0);
    EXPECT_EQ(a.capture.f1.size(), graf.f1.size());
    EXPECT_EQ(a.capture.f1.type(), CV_8UC3);
    ASSERT_TRUE(a.capture.isPair());
    // the same warp on both frames: equal frames stay equal but for their own noise
    EXPECT_LT(cv::norm(a.capture.f1, a.capture.f2, cv::NORM_L1) / double(graf.f1.total() * 3), 8.0);
    for (const char* part :
         {"crop", "zoomed back", "rotated", "corners", "gain", "bias", "gamma", "blur", "noise"})
        EXPECT_NE(a.recipe.find(part), std::string::npos) << part << " not in " << a.recipe;
    srs::SceneCapture grey = srs::loadSceneCapture(file);
    cv::Mat g;
    cv::cvtColor(grey.f1, g, cv::COLOR_BGR2GRAY);
    cv::cvtColor(g, grey.f1, cv::COLOR_GRAY2BGR);
    grey.greyscale = true;
    const auto gv = srs::syntheticView(grey, 7, 0);
    std::vector<cv::Mat> bgr;
    cv::split(gv.capture.f1, bgr);
    EXPECT_EQ(cv::norm(bgr[0], bgr[2], cv::NORM_INF), 0.0);
    EXPECT_TRUE(gv.capture.greyscale);
    EXPECT_THROW((void)srs::syntheticView(srs::SceneCapture{}, 1, 0), srs::Error);
}

// Synthetic views as the same-place distribution, on real photos with a known answer: two
// views of each of graf1, box and home are revisits of their reference, so they score above
// every cross-place comparison of the three (measured independently here by
// calibrateDecision); they are marked same-place and synthetic, never move the floors, and
// the note counts them.
TEST(DecisionCalibration, SyntheticViewsAreTheSamePlaceDistribution) {
    for (const char* f : {"graf1.png", "box.png", "home.jpg"})
        if (!fs::exists(fs::path(SRS_OPENCV_SAMPLES) / f))
            GTEST_SKIP() << f << " not installed (opencv-doc)";
    // the real-photo profile, whose calibrated decision the views are for
    // (resources/params/real_photos.json; with the thesis's parameters one view of the
    // small box.png gets fewer than 20 matches and scores 0)
    srs::Parameters p = srs::loadParameters(SRS_SOURCE_DIR "/resources/params/real_photos.json");
    p.features.threads = 1;
    const std::vector<srs::ReferenceScene> refs = {encoded("graf1.png", "graf1", "graf1", p),
                                                   encoded("box.png", "box", "box", p),
                                                   encoded("home.jpg", "home", "home", p)};
    std::vector<srs::SceneCapture> frames;
    for (const char* f : {"graf1.png", "box.png", "home.jpg"})
        frames.push_back(srs::loadSceneCapture(fs::path(SRS_OPENCV_SAMPLES) / f));
    auto c = srs::calibrateDecision(refs, p, 2);
    ASSERT_EQ(c.crossPlace, 6u);
    srs::setCalibratedFloors(c, 0.01, 6, 0.001);
    const double floorBefore = c.dMin;
    double cross = 0;
    for (const auto& x : c.comparisons)
        cross = std::max(cross, x.gc);
    const auto synthetic = srs::syntheticSamePlaceComparisons(refs, frames, p, 2, 2);
    ASSERT_EQ(synthetic.size(), 6u);
    for (const auto& x : synthetic) {
        EXPECT_TRUE(x.samePlace && x.synthetic);
        EXPECT_EQ(x.test.rfind(x.reference + " (synthetic view ", 0), 0u) << x.test;
        EXPECT_GT(x.gc, cross) << x.test << " N% " << x.nPercent;
    }
    // the same comparisons again (seeded by the scenes' fingerprints)
    const auto again = srs::syntheticSamePlaceComparisons(refs, frames, p, 2, 1);
    for (std::size_t i = 0; i < synthetic.size(); ++i)
        EXPECT_EQ(again[i].gc, synthetic[i].gc);
    c.comparisons.insert(c.comparisons.end(), synthetic.begin(), synthetic.end());
    srs::setCalibratedFloors(c, 0.01, 6, 0.001);
    EXPECT_EQ(c.dMin, floorBefore);
    EXPECT_EQ(c.synthetic, 6u);
    EXPECT_EQ(c.samePlace, 0u);
    EXPECT_EQ(c.syntheticAtOrAboveDMin, 6u);
    const auto notes = srs::calibrationNotes(c);
    EXPECT_NE(notes[0].find("6 of 6 synthetic same-place views"), std::string::npos) << notes[0];
    // a JSON round trip keeps the mark
    const auto back = srs::calibrationFromJson(srs::calibrationToJson(c), "mem");
    std::size_t marked = 0;
    for (const auto& x : back.comparisons)
        marked += x.synthetic ? 1 : 0;
    EXPECT_EQ(marked, 6u);
    // no frames for a reference (a distractor): no views of it
    std::vector<srs::SceneCapture> some = frames;
    some[1] = {};
    EXPECT_EQ(srs::syntheticSamePlaceComparisons(refs, some, p, 2, 2).size(), 4u);
}

}  // namespace
