// Folder import by pattern: the glob rules by hand (what `*` and `?` match,
// the scene name from the first `*`), and a folder laid out like the
// Middlebury sets (one folder per scene) and like *_left/*_right pairs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "srs/database/frame_pattern.hpp"
#include "srs/error.hpp"

namespace fs = std::filesystem;

TEST(GlobMatch, StarNamesTheSceneAndNeverCrossesASlash) {
    EXPECT_EQ(srs::globMatch("*_left.*", "aloe_left.png"), "aloe");
    EXPECT_EQ(srs::globMatch("*_left.*", "a_b_left.jpg"), "a_b");
    EXPECT_EQ(srs::globMatch("*_left.*", "x_left_left.png"), "x_left");  // "_left." must follow
    EXPECT_FALSE(srs::globMatch("*_left.*", "aloe_right.png"));
    EXPECT_FALSE(srs::globMatch("*_left.*", "sub/aloe_left.png"));  // * stops at '/'
    EXPECT_EQ(srs::globMatch("*/view1.*", "Art/view1.png"), "Art");
    EXPECT_FALSE(srs::globMatch("*/view1.*", "Art/view10.png"));  // '.' must follow view1
    EXPECT_FALSE(srs::globMatch("*/view1.png", "Art/view10.png"));
    EXPECT_EQ(srs::globMatch("img??.*", "img07.png"), "png");  // the first *, wherever it is
    EXPECT_EQ(srs::globMatch("img??.png", "img07.png"), "");   // no * : matches, no name
    EXPECT_FALSE(srs::globMatch("img??.*", "img7.png"));
    EXPECT_FALSE(srs::globMatch("a?c", "a/c"));
    EXPECT_EQ(srs::globMatch("*", ""), "");
    EXPECT_EQ(srs::globMatch("**x", "abx"), "");  // the first * is shortest
}

namespace {
struct Folder {
    fs::path root = fs::temp_directory_path() / ("srs-pattern-" + std::to_string(::getpid()));
    Folder() {
        fs::remove_all(root);
        fs::create_directories(root);
    }
    ~Folder() { fs::remove_all(root); }
    void touch(const std::string& relative) const {
        fs::create_directories((root / relative).parent_path());
        std::ofstream(root / relative) << "x";
    }
};
}  // namespace

TEST(FindPatternScenes, PairsSideBySide) {
    const Folder f;
    for (const char* name : {"aloe_left.png", "aloe_right.png", "cones_left.jpg", "cones_right.jpg",
                             "lonely_left.png", "orphan_right.png", "notes.txt", "aloe_left.txt"})
        f.touch(name);
    const auto found = srs::findPatternScenes(f.root, {"*_left.*", "*_right.*"});
    ASSERT_EQ(found.scenes.size(), 2u);
    EXPECT_EQ(found.scenes[0].name, "aloe");
    EXPECT_EQ(found.scenes[0].frames.size(), 2u);
    EXPECT_EQ(found.scenes[0].frames[0].filename(), "aloe_left.png");
    EXPECT_EQ(found.scenes[0].frames[1].filename(), "aloe_right.png");
    EXPECT_TRUE(found.scenes[0].frames[0].is_absolute());
    EXPECT_EQ(found.scenes[1].name, "cones");
    // lonely has no f2, orphan no f1: both named; text files are not images
    ASSERT_EQ(found.skipped.size(), 2u);
    EXPECT_NE(found.skipped[0].find("lonely_left.png"), std::string::npos);
    EXPECT_NE(found.skipped[1].find("orphan_right.png"), std::string::npos);
}

TEST(FindPatternScenes, OneFolderPerSceneAndSingleFrames) {
    const Folder f;
    for (const char* name : {"Art/view1.png", "Art/view5.png", "Art/view3.png", "Books/view1.png",
                             "Books/view5.png", "Books/disp1.png", "view1.png"})
        f.touch(name);
    const auto pairs = srs::findPatternScenes(f.root, {"*/view1.*", "*/view5.*"});
    ASSERT_EQ(pairs.scenes.size(), 2u);
    EXPECT_EQ(pairs.scenes[0].name, "Art");
    EXPECT_EQ(pairs.scenes[0].frames[1].filename(), "view5.png");
    EXPECT_EQ(pairs.scenes[1].name, "Books");
    EXPECT_TRUE(pairs.skipped.empty());
    const auto singles = srs::findPatternScenes(f.root, {"*/view3.*", ""});
    ASSERT_EQ(singles.scenes.size(), 1u);
    EXPECT_EQ(singles.scenes[0].name, "Art");
    EXPECT_EQ(singles.scenes[0].frames.size(), 1u);
}

TEST(FindPatternScenes, BadInputIsNamed) {
    try {
        (void)srs::findPatternScenes("/nonexistent/folder", {"*.png", ""});
        FAIL() << "no error";
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/folder"), std::string::npos);
    }
    const Folder f;
    EXPECT_THROW((void)srs::findPatternScenes(f.root, {"view1.png", ""}), srs::Error);  // no *
    EXPECT_THROW((void)srs::findPatternScenes(f.root, {"*_l.*", "right.png"}), srs::Error);
}
