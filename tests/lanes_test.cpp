// The lighting equation over SIMD lanes (shade/lanes.h, SurfaceShader::shadeLanes): every lane
// must be the scalar path's result to the bit, whatever the lane, the light or the model.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "shade/lighting.h"
#include "shade/surface_shader.h"
#include "test_util.h"

namespace illum {
namespace {

bool sameBits(float a, float b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameBits(Colour a, Colour b) {
    return sameBits(a.r, b.r) && sameBits(a.g, b.g) && sameBits(a.b, b.b);
}

Vector3 randomUnit(std::mt19937& random) {
    std::normal_distribution<float> g;
    return glm::normalize(Vector3(g(random), g(random), g(random)));
}

// Each lane of a vector call against the scalar call on that lane's inputs; the inputs include
// N.L = 0 exactly, L = -V (no halfway vector) and shininess 0, where the functions branch.
TEST(Lanes, EquationFunctionsMatchTheScalarOnesLaneForLane) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> shininess(0, 80);
    for (int round = 0; round < 200; ++round) {
        Vector3 n[kLanes], l[kLanes], v[kLanes];
        for (int i = 0; i < kLanes; ++i) {
            n[i] = randomUnit(random);
            l[i] = randomUnit(random);
            v[i] = randomUnit(random);
        }
        l[1] = -v[1];                                     // L = -V
        l[2] = glm::normalize(glm::cross(n[2], v[2]));    // N.L about 0
        l[3] = Vector3(0, 1, 0), n[3] = Vector3(1, 0, 0); // N.L exactly 0
        const float e = round % 10 == 0 ? 0.0f : shininess(random);
        for (int g = 0; g < kLanes; g += int(Floats::size())) {
            auto lanesOf = [&](const Vector3* a) {
                return Vec3<Floats>(Floats([&](auto i) { return a[g + i].x; }),
                                    Floats([&](auto i) { return a[g + i].y; }),
                                    Floats([&](auto i) { return a[g + i].z; }));
            };
            const Vec3<Floats> N = lanesOf(n), L = lanesOf(l), V = lanesOf(v);
            const Floats lam = lambertOf(N, L);
            const Floats phong = phongSpecularOf(N, L, V, e), blinn = blinnSpecularOf(N, L, V, e),
                         fast = fastSpecularOf(N, L, V, e);
            Attenuation a{Attenuation::Kind::Polynomial, {0.2f, 0.3f, 0.1f}};
            const Floats distance = length(L + V) * 3.0f;
            const Floats polynomial = attenuationOf(a, distance);
            a.kind = Attenuation::Kind::InverseSquare;
            const Floats inverseSquare = attenuationOf(a, distance);
            Light spot;
            spot.type = LightType::Spot;
            spot.direction = n[0];
            spot.angle = 70, spot.penumbra = 20, spot.exponent = round % 3 == 0 ? 0.0f : 2.5f;
            const Floats spotted = spotFactorOf(spot, L);
            for (int i = 0; i < int(Floats::size()); ++i) {
                const int k = g + i;
                SCOPED_TRACE(k);
                EXPECT_TRUE(sameBits(lam[i], lambert(n[k], l[k])));
                EXPECT_TRUE(sameBits(phong[i], phongSpecular(n[k], l[k], v[k], e)));
                EXPECT_TRUE(sameBits(blinn[i], blinnSpecular(n[k], l[k], v[k], e)));
                EXPECT_TRUE(sameBits(fast[i], fastSpecular(n[k], l[k], v[k], e)));
                const float d = glm::length(l[k] + v[k]) * 3.0f;
                a.kind = Attenuation::Kind::Polynomial;
                EXPECT_TRUE(sameBits(polynomial[i], attenuation(a, d)));
                a.kind = Attenuation::Kind::InverseSquare;
                EXPECT_TRUE(sameBits(inverseSquare[i], attenuation(a, d)));
                EXPECT_TRUE(sameBits(spotted[i], spotFactor(spot, l[k])));
            }
        }
    }
}

// Random camera samples of a sphere (front and back faces, any triangle, any barycentrics)
// under random lights of every kind that lanes take (each attenuation, soft- and hard-edged
// spots), every specular model and shading mode, with and without fog (and with fog no
// specular term, ks = 0), in batches of 1 to kLanes: each colour is shadeSample()'s to the bit.
TEST(Lanes, ShadeLanesIsShadeSampleToTheBit) {
    SceneFile file = test::sceneFileFromJson(R"({
      "camera": {"eye": [0.3, 0.5, 4], "target": [0, 0, 0]},
      "materials": {"m": {"color": [0.9, 0.6, 0.3], "ka": 0.2, "kd": 0.7, "ks": 0.5,
                          "shininess": 12, "ke": [0.01, 0.02, 0.03]}},
      "lights": [{"type": "ambient", "color": [0.1, 0.2, 0.3]}],
      "objects": [{"sphere": {"radius": 1, "segments": 12}, "material": "m"}]
    })");
    Scene& scene = file.scene;
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0, 1);
    auto addLights = [&] {
        scene.lights.resize(1);
        Light directional;
        directional.type = LightType::Directional;
        directional.direction = randomUnit(random);
        directional.colour = Colour(0.6f, 0.5f, 0.4f);
        Light point;
        point.position = 2.0f * randomUnit(random);
        point.attenuation = {Attenuation::Kind::Polynomial, {1, 0.2f, 0.05f}};
        Light square = point;
        square.position = 1.5f * randomUnit(random);
        square.attenuation.kind = Attenuation::Kind::InverseSquare;
        Light spot = point;
        spot.type = LightType::Spot;
        spot.position = 3.0f * randomUnit(random);
        spot.direction = glm::normalize(-spot.position + 0.3f * randomUnit(random));
        spot.angle = 30, spot.penumbra = 10, spot.exponent = 3;
        Light plain = point; // no attenuation
        plain.position = 2.5f * randomUnit(random);
        plain.attenuation.kind = Attenuation::Kind::None;
        Light hard = spot; // a hard edge, no exponent
        hard.direction = glm::normalize(-hard.position + 0.5f * randomUnit(random));
        hard.angle = 40, hard.penumbra = 0, hard.exponent = 0;
        scene.lights.insert(scene.lights.end(), {directional, point, square, spot, plain, hard});
    };
    const Mesh& mesh = scene.meshes[0];
    for (const auto& [shadingName, shading] : kShadingNames)
        for (const auto& [specularName, specular] : kSpecularNames)
            for (bool fog : {false, true}) {
                SCOPED_TRACE(shadingName + " " + specularName + (fog ? " fog" : ""));
                // with fog, a material with no specular term (ks = 0)
                scene.materials[0].ks = Colour(fog ? 0.0f : 0.5f);
                addLights();
                scene.fog.reset();
                if (fog)
                    scene.fog = Fog{Colour(0.3f, 0.3f, 0.4f), 3, 5, 1, 0.2f};
                RenderOptions options = file.options;
                options.shading = shading;
                options.specular = specular;
                const SurfaceShader shader(scene, options, nullptr);
                ASSERT_TRUE(shader.shadesInLanes(0));
                for (int batch = 0; batch < 30; ++batch) {
                    SampleLanes lanes;
                    lanes.count = 1 + batch % kLanes;
                    SurfaceHit hits[kLanes];
                    for (int i = 0; i < lanes.count; ++i) {
                        // Neighbours often share a triangle, as a run of a tile's row does.
                        const auto triangle =
                            i > 0 && random() % 2 == 0
                                ? lanes.triangle[i - 1]
                                : std::uint32_t(random() % std::uint32_t(mesh.triangles.size()));
                        const float a = unit(random), b = unit(random) * (1 - a);
                        const glm::vec3 bary(a, b, 1 - a - b);
                        const bool front = random() % 4 != 0;
                        const float zEye = 2.5f + 3 * unit(random);
                        lanes.triangle[i] = triangle;
                        for (int c = 0; c < 3; ++c)
                            lanes.bary[c][i] = bary[c];
                        lanes.frontFacing[i] = front;
                        lanes.zEye[i] = zEye;
                        hits[i] = {0, triangle, bary, front, {scene.camera.eye, Vector3(0, 0, -1)}};
                    }
                    Colour out[kLanes];
                    shader.shadeLanes(lanes, out);
                    for (int i = 0; i < lanes.count; ++i) {
                        RayCounts rays;
                        const Colour expected = shader.shadeSample(hits[i], lanes.zEye[i], rays);
                        EXPECT_TRUE(sameBits(out[i], expected))
                            << "lane " << i << " of " << lanes.count << ": " << out[i].r << " "
                            << out[i].g << " " << out[i].b << " vs " << expected.r << " "
                            << expected.g << " " << expected.b;
                    }
                }
            }
}

// A shadow query that sees every light: the scalar path, with factors f_att x 1.
class AllVisible final : public LightVisibility {
public:
    Colour visible(std::size_t, const SurfacePoint&, const Incidence&) const override {
        return Colour(1);
    }
};

// Gouraud's vertex colours, lit up front: in lanes without shadows, one by one with a shadow
// query (which here sees everything); the same bits at every vertex of the sphere.
TEST(Lanes, GouraudVertexColoursLitInLanesAreTheScalarOnes) {
    SceneFile file = test::sceneFileFromJson(R"({
      "camera": {"eye": [0.3, 0.5, 4], "target": [0, 0, 0]},
      "render": {"shading": "gouraud"},
      "materials": {"m": {"color": [0.9, 0.6, 0.3], "ka": 0.2, "kd": 0.7, "ks": 0.5,
                          "shininess": 12}},
      "lights": [{"type": "ambient", "color": [0.1, 0.2, 0.3]},
                 {"type": "point", "position": [2, 1, 2], "attenuation": [1, 0.2, 0.05]},
                 {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "angle": 30,
                  "penumbra": 10, "exponent": 2},
                 {"type": "directional", "direction": [-1, -1, -1]}],
      "objects": [{"sphere": {"radius": 1, "segments": 13}, "material": "m"}]
    })");
    const Mesh& mesh = file.scene.meshes[0];
    const AllVisible all;
    for (const auto& [name, specular] : kSpecularNames) {
        SCOPED_TRACE(name);
        file.options.specular = specular;
        const SurfaceShader lanes(file.scene, file.options, nullptr);
        const SurfaceShader scalar(file.scene, file.options, &all);
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
            for (int corner = 0; corner < 3; ++corner) {
                glm::vec3 bary(0);
                bary[corner] = 1;
                const SurfaceHit hit{0, t, bary, true, {file.scene.camera.eye, Vector3(0, 0, -1)}};
                ASSERT_TRUE(sameBits(lanes.shade(hit), scalar.shade(hit))) << t << " " << corner;
            }
    }
}

// What lanes do not take goes sample by sample: shadows, area lights, maps, reflecting
// materials.
TEST(Lanes, FeaturesLanesDoNotCoverTakeTheScalarPath) {
    SceneFile file = test::sceneFileFromJson(R"({
      "camera": {"eye": [0, 0, 6], "target": [0, 0, 0]},
      "materials": {"plain": {"kd": 0.7}, "mirror": {"kd": 0.2, "reflectivity": 0.5}},
      "lights": [{"type": "point", "position": [0, 3, 0]}],
      "objects": [{"sphere": {"radius": 1}, "material": "plain"},
                  {"sphere": {"radius": 1}, "material": "mirror", "translate": [3, 0, 0]}]
    })");
    {
        const SurfaceShader shader(file.scene, file.options, nullptr);
        EXPECT_TRUE(shader.shadesInLanes(0));
        EXPECT_FALSE(shader.shadesInLanes(1));
    }
    Light area;
    area.type = LightType::Area;
    area.u = Vector3(1, 0, 0), area.v = Vector3(0, 0, 1);
    file.scene.lights.push_back(area);
    const SurfaceShader shader(file.scene, file.options, nullptr);
    EXPECT_FALSE(shader.shadesInLanes(0));
}

} // namespace
} // namespace illum
