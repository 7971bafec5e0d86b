// Warnings where Gouraud or flat shading loses a spot light (shade/spot_sampling): a narrow cone
// on a two-triangle floor lights no corner and no centroid; on a finer floor it lights some.
#include <gtest/gtest.h>

#include <cstring>

#include "shade/spot_sampling.h"
#include "test_util.h"

namespace illum {
namespace {

// A 10 x 10 floor of `segments` squares a side under a spot of half-angle `angle` at its
// centre, pointing `down` (or up, away from it), and a cube off to the side.
std::string spotScene(int segments, double angle, bool down = true, bool withSpot = true) {
    return std::string(R"({"image": {"width": 40, "height": 30},
 "camera": {"eye": [0, 6, 8], "target": [0, 0, 0]},
 "lights": [{"type": "ambient", "color": [0.1, 0.1, 0.1]})") +
           (withSpot ? std::string(
                           R"(, {"type": "spot", "position": [0.3, 4, 0.2], "direction": [0, )") +
                           (down ? "-1" : "1") + ", 0], \"angle\": " + std::to_string(angle) + "}"
                     : std::string()) +
           R"(],
 "objects": [{"cube": {}, "translate": [4, 0.5, 4]},
             {"plane": {"size": 10, "segments": )" +
           std::to_string(segments) + "}}]}";
}

std::vector<std::string> warningsFor(const std::string& json, Shading shading) {
    SceneFile file = test::sceneFileFromJson(json);
    file.options.shading = shading;
    return missedSpotWarnings(file.scene, file.options);
}

TEST(MissedSpot, GouraudOnACoarseFloorIsWarnedOf) {
    const auto warnings = warningsFor(spotScene(1, 10), Shading::Gouraud);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "spot light lights[1] falls on objects[1], but gouraud shading lights it only at "
              "its vertices, and none is inside the cone: the spot is lost there (phong "
              "shading, or a finer mesh, keeps it)");
}

TEST(MissedSpot, FlatOnACoarseFloorIsWarnedOf) {
    const auto warnings = warningsFor(spotScene(1, 10), Shading::Flat);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("flat shading lights it only at its triangles' centroids"),
              std::string::npos);
}

// The warning says what the picture shows: the spot adds nothing to the Gouraud floor.
TEST(MissedSpot, TheWarnedSpotAddsNothingToTheImage) {
    for (Shading shading : {Shading::Gouraud, Shading::Flat}) {
        SceneFile with = test::sceneFileFromJson(spotScene(1, 10));
        SceneFile without = test::sceneFileFromJson(spotScene(1, 10, true, false));
        with.options.shading = without.options.shading = shading;
        const Image a = test::renderScene(with), b = test::renderScene(without);
        EXPECT_EQ(0,
                  std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Colour)));
        with.options.shading = Shading::Phong;
        const Image phong = test::renderScene(with);
        EXPECT_NE(
            0, std::memcmp(phong.pixels.data(), b.pixels.data(), b.pixels.size() * sizeof(Colour)))
            << "Phong shading sees the spot";
    }
}

TEST(MissedSpot, NoWarningWhereTheModeSamplesTheCone) {
    EXPECT_TRUE(warningsFor(spotScene(1, 10), Shading::Phong).empty());
    // 40 segments: vertices and centroids a quarter unit apart, some inside a 10-degree cone.
    EXPECT_TRUE(warningsFor(spotScene(40, 10), Shading::Gouraud).empty());
    EXPECT_TRUE(warningsFor(spotScene(40, 10), Shading::Flat).empty());
    // A cone wide enough to hold the floor's corners.
    EXPECT_TRUE(warningsFor(spotScene(1, 70), Shading::Gouraud).empty());
}

TEST(MissedSpot, NoWarningWhereTheConeFallsOnNothing) {
    EXPECT_TRUE(warningsFor(spotScene(1, 10, false), Shading::Gouraud).empty());
}

// An object's own "shading" is the one that counts.
TEST(MissedSpot, AnObjectsOwnShadingCounts) {
    std::string json = spotScene(1, 10);
    json.replace(json.find(R"({"plane")"), 1, R"({"shading": "gouraud", )");
    EXPECT_EQ(warningsFor(json, Shading::Phong).size(), 1u);
}

} // namespace
} // namespace illum
