// A material's maps and the shading modes: flat and Gouraud shading light the untextured
// material and let only the colour, kd and ks maps modulate it, so a ka, ke or shininess map
// under them is a warning naming the object (it was dropped without a word).
#include <gtest/gtest.h>

#include <string>

#include "scene/scene_loader.h"
#include "shade/mapped_material.h"

namespace illum {
namespace {

// A sphere whose material "m" has `keys`, under `shading`.
SceneFile sphereWith(const std::string& keys, const std::string& shading) {
    return parseScene(R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
        "render": {"shading": ")" +
                          shading + R"("},
        "textures": {"t": {"checker": {"squares": 4}}},
        "materials": {"m": {)" +
                          keys + R"(}},
        "objects": [{"sphere": {}, "material": "m"}]})",
                      "test.json", ".");
}

std::vector<std::string> warningsOf(const SceneFile& file) {
    return phongOnlyMapWarnings(file.scene, file.options);
}

TEST(MappedMaterial, KaKeAndShininessMapsUnderFlatOrGouraudShadingAreAWarning) {
    const std::string keys = R"("ka": 1, "ke": 0.5, "ka_map": "t", "ke_map": "t")";
    EXPECT_EQ(warningsOf(sphereWith(keys, "gouraud")),
              std::vector<std::string>{
                  "objects[0] has a ka and ke map, but gouraud shading lights it at its vertices "
                  "and cannot apply it (phong shading does; the colour, kd and ks maps modulate "
                  "what flat and gouraud shading light)"});
    EXPECT_EQ(warningsOf(sphereWith(R"("shininess_map": "t")", "flat")).size(), 1u);
    EXPECT_TRUE(warningsOf(sphereWith(keys, "phong")).empty());
    // Modulated as the warning says: no warning.
    EXPECT_TRUE(
        warningsOf(sphereWith(R"("color_map": "t", "kd_map": "t", "ks_map": "t")", "gouraud"))
            .empty());
    // A ke map of a material that emits nothing changes nothing under any shading.
    EXPECT_TRUE(warningsOf(sphereWith(R"("ke_map": "t")", "flat")).empty());
}

} // namespace
} // namespace illum
