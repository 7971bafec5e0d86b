// The eye (image/eye): the published matrices reproduced, white and greys kept by every
// simulation, a dichromat's confusion line collapsed to one colour, severity 0 the identity,
// and the filter (1,1,1) byte-identical to no eye at all.
#include <gtest/gtest.h>

#include <cstring>

#include "test_util.h"

namespace illum {
namespace {

// Entries of Machado, Oliveira & Fernandes 2009's table (supplementary page), typed from it.
TEST(Machado, ReproducesThePublishedMatrices) {
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::L, 1)[0][0], 0.152286f); // protanopia
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::L, 1)[0][1], 1.052583f);
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::L, 1)[2][2], 1.051998f);
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::M, 1)[1][0], 0.280085f); // deuteranopia
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::S, 1)[2][1], 0.691367f); // tritanopia
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::L, 0.3f)[0][1], 0.465641f);
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::M, 0.5f)[0][2], -0.155259f);
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::M, 0.7f)[1][1], 0.731012f);
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::S, 0.6f)[0][0], 1.104996f);
    EXPECT_FLOAT_EQ(machadoMatrix(Cone::S, 0.9f)[1][2], 0.127074f);
}

// Between two published severities, linearly (as the authors, and colorspacious, do): 0.531 is
// 0.31 of the way from the 0.5 matrix to the 0.6 one.
TEST(Machado, InterpolatesBetweenTheTwoNearestSeverities) {
    const RgbMatrix m = machadoMatrix(Cone::M, 0.531f);
    EXPECT_NEAR(m[0][0], 0.69 * 0.547494 + 0.31 * 0.498864, 1e-5);
    EXPECT_NEAR(m[1][2], 0.69 * 0.036566 + 0.31 * 0.039929, 1e-5);
    EXPECT_NEAR(m[2][1], 0.69 * 0.027275 + 0.31 * 0.030969, 1e-5);
    const RgbMatrix p = machadoMatrix(Cone::L, 0.95f);
    EXPECT_NEAR(p[0][0], 0.5 * 0.203876 + 0.5 * 0.152286, 1e-5);
}

// Brettel, Viénot & Mollon 1997 as libDaltonLens evaluates it for linear sRGB.
TEST(Brettel, ReproducesThePublishedProjections) {
    EXPECT_FLOAT_EQ(brettelProjection(Cone::L).first[0][1], 1.19548f);
    EXPECT_FLOAT_EQ(brettelProjection(Cone::L).second[1][2], 0.03892f);
    EXPECT_FLOAT_EQ(brettelProjection(Cone::M).first[0][0], 0.36477f);
    EXPECT_FLOAT_EQ(brettelProjection(Cone::S).second[2][0], -0.37562f);
    EXPECT_FLOAT_EQ(brettelProjection(Cone::S).separationNormal.x, 0.03901f);
}

// The two half-planes meet along the separation plane: a colour on it is projected alike by both
// (to the 5 decimals the matrices are given in).
TEST(Brettel, HalfPlanesAgreeOnTheSeparationPlane) {
    for (Cone cone : {Cone::L, Cone::M, Cone::S}) {
        const BrettelProjection& b = brettelProjection(cone);
        const Colour n = b.separationNormal;
        // Two colours on the plane, with the neutral axis (white is on it) spanning it.
        const Colour onPlane = glm::normalize(glm::cross(n, Colour(1))) + Colour(1);
        for (Colour c : {Colour(0.5f), onPlane}) {
            ASSERT_NEAR(glm::dot(n, c), 0, 1e-6);
            for (int i = 0; i < 3; ++i) {
                const float first =
                    glm::dot(Colour(b.first[i][0], b.first[i][1], b.first[i][2]), c);
                const float second =
                    glm::dot(Colour(b.second[i][0], b.second[i][1], b.second[i][2]), c);
                EXPECT_NEAR(first, second, 1e-3) << "cone " << int(cone) << ", row " << i;
            }
        }
    }
}

// Every eye these tests try: each vision by each model it has, the anomalies at 21 severities.
std::vector<Eye> everyEye() {
    std::vector<Eye> eyes;
    for (const auto& [name, vision] : kVisionNames) {
        Eye eye;
        eye.vision = vision;
        if (takesSeverity(vision)) {
            for (int s = 0; s <= 20; ++s) {
                eye.severity = s / 20.0f;
                eyes.push_back(eye);
            }
            continue;
        }
        eyes.push_back(eye);
        if (brettelSimulates(vision)) {
            eye.model = VisionModel::Brettel;
            eyes.push_back(eye);
        }
    }
    return eyes;
}

std::string describe(const Eye& eye) {
    return nameOf(kVisionNames, eye.vision) + " " + nameOf(kVisionModelNames, eye.model) + " " +
           (eye.severity ? std::to_string(*eye.severity) : "");
}

TEST(Vision, KeepsWhiteAndEveryGrey) {
    for (const Eye& eye : everyEye()) {
        const VisionSimulation seen(eye);
        for (int k = 0; k <= 255; ++k) {
            const Colour grey(k / 255.0f);
            const Colour out = seen(grey);
            ASSERT_NEAR(out.r, grey.r, 2e-5) << describe(eye) << " grey " << k;
            ASSERT_NEAR(out.g, grey.g, 2e-5) << describe(eye) << " grey " << k;
            ASSERT_NEAR(out.b, grey.b, 2e-5) << describe(eye) << " grey " << k;
            for (Display display : {Display::Linear, Display::Srgb})
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(encode(out[c], display), encode(grey[c], display))
                        << describe(eye) << " grey " << k;
        }
    }
}

TEST(Vision, SeverityZeroIsTheIdentity) {
    for (Vision vision : {Vision::Protanomaly, Vision::Deuteranomaly, Vision::Tritanomaly}) {
        Eye eye;
        eye.vision = vision;
        eye.severity = 0;
        const VisionSimulation seen(eye);
        EXPECT_TRUE(seen.identity());
        for (Colour c : {Colour(1, 0, 0), Colour(0, 1, 0), Colour(0.2f, 0.7f, 0.05f)})
            EXPECT_EQ(seen(c), c);
        // The table's first matrix itself is the identity, so the interpolation is exact too.
        const RgbMatrix m = machadoMatrix(vision == Vision::Protanomaly     ? Cone::L
                                          : vision == Vision::Deuteranomaly ? Cone::M
                                                                            : Cone::S,
                                          0);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                EXPECT_EQ(m[i][j], i == j ? 1.0f : 0.0f);
    }
}

// A protanope confuses colours that differ only in the response of the missing L cone: the
// line through red along the direction the simulation cannot see. For a dichromat the matrix
// is singular (its rows span a plane), and that direction is the cross product of two rows; a
// mistyped entry would make it see along it. Red (1, 0, 0) and the partner where the line
// leaves the gamut, a dark green, are then one colour to within 1/255.
void expectConfused(const Eye& eye, const RgbMatrix& m) {
    const Colour r0(m[0][0], m[0][1], m[0][2]), r1(m[1][0], m[1][1], m[1][2]);
    const Colour unseen = glm::cross(r0, r1) / glm::cross(r0, r1).x; // (1, -, -)
    const Colour red(1, 0, 0), partner = red - unseen;
    ASSERT_NEAR(partner.r, 0, 1e-6);
    ASSERT_GT(partner.g, 0.1f) << "a green, far from red";
    const VisionSimulation seen(eye);
    for (Display display : {Display::Linear, Display::Srgb})
        for (int c = 0; c < 3; ++c)
            EXPECT_LE(std::abs(encode(seen(red)[c], display) - encode(seen(partner)[c], display)),
                      1)
                << describe(eye) << ", channel " << c;
}

TEST(Vision, AProtanopeSeesRedAndItsConfusionPartnerAsOne) {
    Eye machado;
    machado.vision = Vision::Protanopia;
    expectConfused(machado, machadoMatrix(Cone::L, 1));
    Eye brettel = machado;
    brettel.model = VisionModel::Brettel;
    const BrettelProjection& b = brettelProjection(Cone::L);
    // Red and its partner lie on the same side of the separation plane, so one matrix sees both.
    ASSERT_GE(glm::dot(b.separationNormal, Colour(1, 0, 0)), 0);
    expectConfused(brettel, b.first);
}

// The anomalous trichromat at severity 1 is the dichromat (Machado's table ends there).
TEST(Vision, SeverityOneIsTheDichromacy) {
    const Colour c(0.8f, 0.3f, 0.1f);
    Eye anomaly, dichromacy;
    anomaly.vision = Vision::Deuteranomaly;
    anomaly.severity = 1;
    dichromacy.vision = Vision::Deuteranopia;
    EXPECT_EQ(VisionSimulation(anomaly)(c), VisionSimulation(dichromacy)(c));
}

TEST(Vision, AchromatopsiaSeesRec709Luminance) {
    Eye eye;
    eye.vision = Vision::Achromatopsia;
    const Colour seen = VisionSimulation(eye)(Colour(1, 0, 0));
    EXPECT_FLOAT_EQ(seen.r, 0.2126f);
    EXPECT_EQ(seen.r, seen.g);
    EXPECT_EQ(seen.g, seen.b);
    EXPECT_FLOAT_EQ(VisionSimulation(eye)(Colour(0, 1, 0)).g, 0.7152f);
}

// Out-of-gamut results (a protanope's red from saturated blue is negative) are clamped
// to what a display shows.
TEST(Vision, ClampsToTheDisplayableRange) {
    Eye eye;
    eye.vision = Vision::Protanopia;
    const Colour seen = VisionSimulation(eye)(Colour(0, 0, 1)); // row 0: -0.204868
    EXPECT_EQ(seen.r, 0.0f);
}

TEST(Eye, ProblemsNameTheKeyAtFault) {
    Eye eye;
    eye.vision = Vision::Protanomaly;
    EXPECT_EQ(eyeProblem(eye).key, "vision"); // no severity
    eye.severity = 0.5f;
    EXPECT_EQ(eyeProblem(eye).message, "");
    eye.model = VisionModel::Brettel;
    EXPECT_EQ(eyeProblem(eye).key, "model");
    eye.vision = Vision::Protanopia;
    EXPECT_EQ(eyeProblem(eye).key, "severity");
    eye.severity.reset();
    EXPECT_EQ(eyeProblem(eye).message, "");
}

const char* kColouredScene = R"({
  "image": {"width": 48, "height": 32, "background": [0.1, 0.3, 0.6]},
  "camera": {"eye": [0, 0, 4], "target": [0, 0, 0]},
  "materials": {"red": {"color": [0.9, 0.1, 0.1], "ks": 0.5},
                "green": {"color": [0.1, 0.8, 0.2]}},
  "lights": [{"type": "ambient", "color": [0.2, 0.2, 0.2]},
             {"type": "point", "position": [2, 2, 4], "color": [1.4, 1.2, 1]}],
  "objects": [{"sphere": {"radius": 0.8, "segments": 24}, "material": "red",
               "translate": [-0.9, 0, 0]},
              {"cube": {"size": 1.2}, "material": "green", "translate": [0.9, 0, 0]}]
  %EYE%
})";

std::string scene(const std::string& eye) {
    std::string json = kColouredScene;
    json.replace(json.find("%EYE%"), 5, eye);
    return json;
}

// The filter (1, 1, 1) multiplies by exactly 1: every algorithm's image, with either tone, is
// the one without an eye block, bit for bit.
TEST(EyeFilter, WhiteFilterIsByteIdenticalToNoEye) {
    for (const auto& [name, hsr] : kHsrNames)
        for (Tone tone : {Tone::Clamp, Tone::Normalize}) {
            SceneFile plain = test::sceneFileFromJson(scene(""));
            SceneFile white = test::sceneFileFromJson(scene(R"(, "eye": {"filter": [1, 1, 1]})"));
            plain.options.hsr = white.options.hsr = hsr;
            plain.options.tone = white.options.tone = tone;
            const Image a = test::renderScene(plain), b = test::renderScene(white);
            EXPECT_EQ(
                0, std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Colour)))
                << name;
        }
}

// The filter acts before tone, on the light arriving: where the plain render is not clamped,
// the filtered one is exactly filter times it.
TEST(EyeFilter, MultipliesTheLinearColourBeforeTone) {
    const SceneFile plain = test::sceneFileFromJson(scene(""));
    const SceneFile tinted =
        test::sceneFileFromJson(scene(R"(, "eye": {"filter": [1, 0.5, 0.25]})"));
    const Image before = test::renderScene(plain), after = test::renderScene(tinted);
    int unclamped = 0;
    for (std::size_t i = 0; i < after.pixels.size(); ++i) {
        const Colour c = before.pixels[i];
        if (c.r < 1 && c.g < 1 && c.b < 1) {
            ++unclamped;
            EXPECT_EQ(after.pixels[i], c * Colour(1, 0.5f, 0.25f));
        }
    }
    EXPECT_GT(unclamped, int(after.pixels.size()) / 2);
}

// Scan-line streams its rows into the PNG (twice for normalize): the eye acts there as it does
// on a whole image, so the file is the one render() gives.
TEST(EyeFilter, StreamedRowsSeeTheSameEye) {
    test::TempDir dir;
    SceneFile file = test::sceneFileFromJson(
        scene(R"(, "eye": {"filter": [0.9, 0.6, 1], "vision": "deuteranomaly", "severity": 0.7})"));
    file.options.hsr = Hsr::Scanline;
    for (Tone tone : {Tone::Clamp, Tone::Normalize}) {
        file.options.tone = tone;
        Stats stats;
        renderToFile(file.scene, file.options, (dir / "streamed.png").string(), stats);
        writePng(test::renderScene(file), (dir / "whole.png").string());
        EXPECT_EQ(test::readFile(dir / "streamed.png"), test::readFile(dir / "whole.png"));
    }
}

} // namespace
} // namespace illum
