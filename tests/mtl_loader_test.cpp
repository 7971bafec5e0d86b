// MTL texture maps: map_Kd, map_Ka, map_Ks, map_Ke, map_Ns and map_d onto their material slots,
// decoded once each; the options -o, -s and -clamp, the specification's others and unknown ones
// a warning at their line and column; a missing, outside or broken file an error at the MTL's
// line and column of its name; Ni 0 taken as 1; a nameless newmtl skipped. And a rendered texel: an
// OBJ quad whose map_Kd is a 2 x 2 image shows each texel in its own quarter, the image's top row
// at the top.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene/obj_loader.h"
#include "test_util.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

// A 2 x 2 image: red, green on the top row; blue, white below.
const std::string kFourTexels = test::fourTexelPng();

// An OBJ in `dir` with one triangle using material "m" of `mtl`, and its path.
std::string objWithMtl(const test::TempDir& dir, const std::string& mtl) {
    dir.write("m.mtl", mtl);
    return dir.write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                              "usemtl m\nf 1/1 2/2 3/3\n");
}

// The same model, loaded, with t.png (kFourTexels) beside it.
ObjModel loadWithTexture(const test::TempDir& dir, const std::string& mtl) {
    dir.write("t.png", kFourTexels);
    return loadObj(objWithMtl(dir, mtl));
}

std::string errorOf(const std::string& path, const Limits& limits = {}) {
    try {
        loadObj(path, limits);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(loaded without an error)";
}

std::string canonical(const test::TempDir& dir, const std::string& name) {
    return fs::weakly_canonical(dir / name).string();
}

TEST(MtlLoader, EachMapGoesOntoItsSlotAndEachFileIsDecodedOnce) {
    test::TempDir dir;
    ObjModel model = loadWithTexture(dir, "newmtl m\nKd 1 1 1\nmap_Kd t.png\nmap_Ka t.png\n"
                                          "map_Ks t.png\nmap_Ke t.png\nmap_Ns t.png\n"
                                          "map_d t.png\n");
    ASSERT_EQ(model.materials.size(), 1u);
    const MaterialMaps& maps = model.materials[0].maps;
    for (const TextureMap* map :
         {&maps.colour, &maps.ka, &maps.ks, &maps.ke, &maps.shininess, &maps.alpha})
        ASSERT_TRUE(*map);
    EXPECT_FALSE(maps.kd); // Kd is Od in illum: map_Kd is the colour map
    // Colour maps share one decoding, sRGB-decoded; data maps another, as stored.
    EXPECT_EQ(maps.colour.texture, maps.ka.texture);
    EXPECT_EQ(maps.colour.texture, maps.ke.texture);
    EXPECT_EQ(maps.shininess.texture, maps.alpha.texture);
    EXPECT_NE(maps.colour.texture, maps.shininess.texture);
    EXPECT_EQ(maps.colour.texture->level(0).at(1, 1), glm::vec4(1));
    EXPECT_EQ(maps.colour.texture->level(0).at(0, 0), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(std::count(model.files.begin(), model.files.end(), canonical(dir, "t.png")), 1);
    EXPECT_EQ(model.textureBytes, 2 * Texture::bytes(2, 2));
    // The defaults: no placement, repeat, trilinear.
    EXPECT_EQ(maps.colour.scale, TexCoord(1));
    EXPECT_EQ(maps.colour.offset, TexCoord(0));
    EXPECT_EQ(maps.colour.sampling.wrap, TextureWrap::Repeat);
    EXPECT_EQ(maps.colour.sampling.filter, TextureFilter::Trilinear);
}

TEST(MtlLoader, OffsetScaleAndClampAreRead) {
    test::TempDir dir;
    ObjModel model = loadWithTexture(dir, "newmtl m\n"
                                          "map_Kd -o 0.25 0.5 -s 2 3 4 -clamp on t.png\n"
                                          "map_Ks -s 2 -o -1 -clamp off t.png\n"
                                          "map_Ke -clamp on -clamp off t.png\n");
    EXPECT_TRUE(model.warnings.empty());
    const MaterialMaps& maps = model.materials.at(0).maps;
    EXPECT_EQ(maps.colour.offset, TexCoord(0.25f, 0.5f));
    EXPECT_EQ(maps.colour.scale, TexCoord(2, 3)); // w places 3D textures: not kept
    EXPECT_EQ(maps.colour.sampling.wrap, TextureWrap::Clamp);
    EXPECT_EQ(maps.ks.scale, TexCoord(2, 1)); // v keeps its default where only u is given
    EXPECT_EQ(maps.ks.offset, TexCoord(-1, 0));
    EXPECT_EQ(maps.ks.sampling.wrap, TextureWrap::Repeat);
    EXPECT_EQ(maps.ke.sampling.wrap, TextureWrap::Repeat); // the last -clamp counts
}

TEST(MtlLoader, OtherOptionsAreWarningsAtTheirLineAndColumn) {
    test::TempDir dir;
    ObjModel model = loadWithTexture(dir, "newmtl m\n"
                                          "map_Kd -blendu off -mm 0 1 t.png\n"
                                          "map_Ks  -frobnicate 1 2 on t.png\n");
    const std::string mtl = canonical(dir, "m.mtl");
    ASSERT_EQ(model.warnings.size(), 3u);
    EXPECT_EQ(model.warnings[0],
              mtl + ":2:8: map_Kd of material m: option -blendu is not supported; ignored");
    EXPECT_EQ(model.warnings[1],
              mtl + ":2:20: map_Kd of material m: option -mm is not supported; ignored");
    EXPECT_EQ(model.warnings[2],
              mtl + ":3:9: map_Ks of material m: unknown option -frobnicate; ignored");
    EXPECT_TRUE(model.materials.at(0).maps.colour);
    EXPECT_TRUE(model.materials.at(0).maps.ks); // its numbers and on/off passed over
}

TEST(MtlLoader, FileNamesKeepTheirSpacesAndTakeBackslashesAsSeparators) {
    test::TempDir dir;
    fs::create_directory(dir / "sub dir");
    dir.write("sub dir/t t.png", kFourTexels);
    // As assimp's spider.mtl names its textures: ".\wal67ar_small.jpg".
    ObjModel model = loadObj(objWithMtl(dir, "newmtl m\nmap_Kd .\\sub dir\\t t.png  \n"));
    EXPECT_TRUE(model.materials.at(0).maps.colour);
}

TEST(MtlLoader, BadMapsAreErrorsAtTheFileNamesLineAndColumn) {
    test::TempDir dir;
    dir.write("t.png", kFourTexels);
    dir.write("words.png", "not an image");
    fs::create_directory(dir / "model");
    const std::string mtl = canonical(dir, "model") + "/m.mtl";
    auto error = [&](const std::string& statement, const Limits& limits = {}) {
        dir.write("model/m.mtl", "newmtl m\n" + statement + "\n");
        return errorOf(dir.write("model/m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                "usemtl m\nf 1 2 3\n"),
                       limits);
    };
    EXPECT_EQ(error("map_Kd -s 2 missing.png"),
              mtl + ":2:13: map_Kd of material m: texture file " + canonical(dir, "model") +
                  "/missing.png: cannot open: No such file or directory");
    EXPECT_EQ(error("map_d ../words.png"),
              mtl + ":2:7: map_d of material m: texture file " + canonical(dir, "words.png") +
                  " is outside the model's folder; allow its folder with --allow-path");
    Limits allowed;
    allowed.allowedFolders = {dir.path().string()};
    EXPECT_EQ(error("map_d ../words.png", allowed), mtl + ":2:7: map_d of material m: texture " +
                                                        canonical(dir, "words.png") +
                                                        ": not a PNG or JPEG file");
    EXPECT_EQ(error("map_Kd ../t.png", allowed), "(loaded without an error)");
    EXPECT_EQ(error("map_Kd -clamp maybe t.png"),
              mtl + ":2:15: map_Kd of material m: -clamp must be on or off");
    EXPECT_EQ(error("map_Kd -o on t.png"),
              mtl + ":2:11: map_Kd of material m: -o must be numbers from -1e+06 to 1e+06");
    EXPECT_EQ(error("map_Kd -s 1e7 t.png"),
              mtl + ":2:11: map_Kd of material m: -s must be numbers from -1e+06 to 1e+06");
    EXPECT_EQ(error("map_Kd -o ../t.png"),
              mtl + ":2:11: map_Kd of material m: -o must be numbers from -1e+06 to 1e+06");
    EXPECT_EQ(error("map_Ks -clamp"), mtl + ":2:8: map_Ks of material m: -clamp needs a value");
    EXPECT_EQ(error("map_Ks"), mtl + ":2:1: map_Ks of material m needs a file name");
}

TEST(MtlLoader, NiZeroIsTakenAsOneWithAWarning) {
    // Exporters write Ni 0 where no index was set (assimp's regr_3429812.mtl).
    test::TempDir dir;
    ObjModel model = loadObj(objWithMtl(dir, "newmtl m\nillum 7\nNi 0\n"));
    ASSERT_EQ(model.warnings.size(), 1u);
    EXPECT_EQ(model.warnings[0], canonical(dir, "m.mtl") +
                                     ":3: Ni of material m is 0, which exporters write for no "
                                     "index; taken as 1");
    EXPECT_FLOAT_EQ(model.materials.at(0).ior, 1.0f);
}

// Blender 2.61 writes `newmtl ` with no name (assimp's empty_mat.mtl): a warning at its line,
// and its statements, even ones that would be errors, are skipped up to the next newmtl.
TEST(MtlLoader, ANamelessNewmtlIsSkippedWithAWarning) {
    test::TempDir dir;
    ObjModel model = loadObj(objWithMtl(dir, "newmtl \nKd not a colour\nnewmtl m\nKd 0.5\n"));
    ASSERT_EQ(model.warnings.size(), 1u);
    EXPECT_EQ(model.warnings[0], canonical(dir, "m.mtl") +
                                     ":1: newmtl without a name (no usemtl can pick it: a bare "
                                     "usemtl is the default material); its statements are "
                                     "skipped");
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].name, "m");
    EXPECT_FLOAT_EQ(model.materials[0].colour.r, 0.5f);
}

// A square of side 2 facing the camera, its texture coordinates from (0, 0) at the bottom left
// to (1, 1) at the top right, unlit (illum 0) so that a pixel is its texel: each quarter of the
// image shows the texel the 2 x 2 map has there, the map's top row (red, green) at the top.
TEST(MtlLoader, AnObjQuadShowsEachTexelInItsQuarter) {
    test::TempDir dir;
    dir.write("t.png", kFourTexels);
    dir.write("q.mtl", "newmtl m\nillum 0\nKd 1 1 1\nmap_Kd t.png\n");
    dir.write("q.obj", "mtllib q.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                       "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3 4/4\n");
    // The square fills the 66 x 66 image exactly (at the distance 1 / tan(fov / 2) = 1), so that
    // pixels 16 and 49 have their centres at 16.5 / 66 = 1/4 and 49.5 / 66 = 3/4.
    const SceneFile file = test::sceneFileFromJson(
        R"({"image": {"width": 66, "height": 66},
            "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 90},
            "lights": [], "objects": [{"mesh": "q.obj"}]})",
        dir.path().string());
    const Image image = test::renderScene(file);
    // Each quarter's centre is its texel's centre: the texel itself, whatever the filter.
    test::expectFourTexelQuarters(image);
}

} // namespace
} // namespace illum
