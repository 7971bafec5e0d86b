#include "gi/radiosity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <set>

#include <glm/gtc/constants.hpp>

#include "core/colour.h"
#include "core/error.h"
#include "core/parallel.h"
#include "gi/emitters.h"
#include "gi/hemicube.h"
#include "gi/light_power.h"
#include "scene/cut_out.h"
#include "shade/lighting.h"
#include "shade/mapped_material.h"

namespace illum {

namespace {

int threadsOf(int threads) {
    return threads > 0 ? threads : defaultThreadCount();
}

// A hemicube's resolution where the settings leave it to the patch count: a patch covers some
// tens of its pixels.
int resolution(int given, std::size_t patches, float perRoot, int least, int most) {
    if (given > 0)
        return given;
    const int side = int(perRoot * std::sqrt(float(patches)));
    return std::clamp(side + side % 2, least, most);
}

// The light each patch receives from the scene's lights (ambient ones give none).
std::vector<Colour> receivedFromLights(const Patches& patches, const CutOuts& cutOuts,
                                       const Hemicube& hemicube,
                                       const RadiositySettings& settings) {
    const std::size_t n = patches.count();
    const int threads = threadsOf(settings.threads);
    std::vector<Colour> power(n, Colour(0));
    const bool anyDelta = std::any_of(
        patches.scene.lights.begin(), patches.scene.lights.end(), [](const Light& light) {
            return light.type != LightType::Area && light.type != LightType::Ambient;
        });
    const std::optional<Bvh> bvh =
        anyDelta ? std::optional<Bvh>(std::in_place, patches.scene, threads) : std::nullopt;
    for (const Light& light : patches.scene.lights) {
        if (light.type != LightType::Area) {
            if (bvh)
                lightPower(patches, *bvh, cutOuts, light, threads, power);
            continue;
        }
        // Each point of the light shoots a share of its power, pi L A / samples, through a
        // hemicube facing the light's front; drawn in parallel batches, summed in point order.
        const int samples = std::max(1, light.samples);
        const Colour exitance = kLightPower * light.colour;
        const float share = light.area() / float(samples);
        const int batch = std::max(1, 2 * threads);
        std::vector<std::vector<float>> rows(std::size_t(batch), std::vector<float>(n, 0.0f));
        for (int first = 0; first < samples; first += batch) {
            const int count = std::min(batch, samples - first);
            parallelFor(count, threads, [&](int k) {
                std::vector<float>& row = rows[std::size_t(k)];
                std::fill(row.begin(), row.end(), 0.0f);
                hemicube.formFactors(patches, &cutOuts, areaLightPoint(light, first + k, 0),
                                     light.direction, kNoPatch, row.data());
            });
            for (int k = 0; k < count; ++k)
                for (std::size_t j = 0; j < n; ++j)
                    power[j] += exitance * (share * rows[std::size_t(k)][j]);
        }
    }
    return power;
}

// What each patch shows at its vertices: its radiosity B, or where its mesh's reflectance or
// emission varies within a patch (variesWithinPatches), the light arriving at it, H, which the
// surface's own reflectance and emission at each point turn into B = E + rho H
// (SurfaceShader::radiosityAt), so that texture detail finer than a patch shows.
std::vector<Colour> shownValues(const Patches& patches, const RadiositySolution& solution) {
    std::vector<Colour> out = solution.radiosity;
    for (std::size_t m = 0; m < patches.scene.meshes.size(); ++m) {
        const Mesh& mesh = patches.scene.meshes[m];
        if (variesWithinPatches(mesh, patches.scene.materials[std::size_t(mesh.material)]))
            std::copy(solution.arriving.begin() + patches.firstPatch[m],
                      solution.arriving.begin() + patches.endOf(m),
                      out.begin() + patches.firstPatch[m]);
    }
    return out;
}

// A point, spot or area light nearer to a patch's centre than the patches are long lights that
// patch unevenly (the inverse square varies across it), and a patch holds only the mean: the pool
// of light beneath is spread over the patch and shown too dim. Said, with the patch size that
// would show it.
std::vector<std::string> nearLightWarnings(const std::vector<Light>& lights, const Patches& patches,
                                           float patchSize) {
    std::vector<std::string> out;
    for (std::size_t l = 0; l < lights.size(); ++l) {
        if (lights[l].type == LightType::Ambient || lights[l].type == LightType::Directional ||
            lights[l].localOnly)
            continue;
        float nearest = std::numeric_limits<float>::infinity();
        for (const Point3& centre : patches.centre)
            nearest = std::min(nearest, glm::length(centre - lights[l].position));
        if (!(nearest < patchSize))
            continue;
        char line[320];
        std::snprintf(line, sizeof line,
                      "radiosity: light %zu is %.3g from the nearest patch's centre, nearer than "
                      "the patches are long (%.3g): the light it casts there is averaged over "
                      "each patch, too dim beneath it; render.patch_size %.2g or less shows it",
                      l, double(nearest), double(patchSize), double(nearest / 2));
        out.emplace_back(line);
    }
    return out;
}

// A patch is one-sided: a two-sided surface's back receives and gives nothing, which the local
// model and the path tracer light. Said once per object.
std::vector<std::string> twoSidedWarnings(const Scene& scene) {
    std::set<int> told;
    std::vector<std::string> out;
    for (const Mesh& mesh : scene.meshes)
        if (scene.materials[std::size_t(mesh.material)].twoSided && told.insert(mesh.object).second)
            out.push_back("radiosity: " +
                          (mesh.object >= 0 ? "objects[" + std::to_string(mesh.object) + "]"
                                            : std::string("a mesh")) +
                          " is two-sided, but a patch receives and gives light on its front "
                          "only: its back is black (the local model and --gi path light both)");
    return out;
}

// Where shownValues() gave a mesh the arriving light, the mesh's surface: its material of
// `sources` (the display scene's before they were cleared) with just what makes E and rho, ke,
// kd, Od and their maps, added to the display scene once per material.
void addSurfaces(Scene& shown, const std::vector<Material>& sources) {
    std::vector<int> surfaceOf(sources.size(), -1);
    for (Mesh& mesh : shown.meshes) {
        const Material& source = sources[std::size_t(mesh.material)];
        if (!variesWithinPatches(mesh, source))
            continue;
        int& surface = surfaceOf[std::size_t(mesh.material)];
        if (surface < 0) {
            surface = int(shown.materials.size());
            Material& added = shown.materials.emplace_back(plainOf(source));
            added.maps.colour = source.maps.colour;
            added.maps.kd = source.maps.kd;
            added.maps.ke = source.maps.ke;
        }
        mesh.radiositySurface = surface;
    }
}

} // namespace

std::uint64_t radiosityBytes(std::uint64_t patches) {
    return patches * patches * sizeof(float) +
           patches * (sizeof(std::vector<float>) + sizeof(float) + 6 * sizeof(Colour) + 1 +
                      kBvhBytesPerTriangle); // a row, its sky share, the colours, the light's BVH
}

RadiositySolution solveRadiosity(const Patches& patches, const RadiositySettings& settings) {
    const std::size_t n = patches.count();
    const int threads = threadsOf(settings.threads);
    RadiositySettings sized = settings;
    sized.hemicubeSide = resolution(settings.hemicubeSide, n, 6, 32, 128);
    const Hemicube hemicube(sized.hemicubeSide);
    const CutOuts cutOuts(patches.scene);
    RadiositySolution out;
    out.radiosity.assign(n, Colour(0));
    out.arriving.assign(n, Colour(0));
    std::vector<Colour> unshot(n, Colour(0));
    std::vector<Colour> power = receivedFromLights(patches, cutOuts, hemicube, sized);
    // Each patch's row of form factors, drawn where it is first needed and kept.
    std::vector<std::vector<float>> rows(n);
    std::vector<float> skyShare(n, 0.0f);
    auto drawRow = [&](std::size_t i) {
        rows[i].assign(n, 0.0f);
        skyShare[i] = hemicube.formFactors(patches, &cutOuts, patches.centre[i], patches.normal[i],
                                           std::uint32_t(i), rows[i].data());
    };
    if (settings.sky != Colour(0)) {
        // Every row first: a patch receives L_sky F_sky, F_sky its hemicube's pixels that see
        // nothing, the radiance a path that leaves the scene sees (the path tracer's sky).
        parallelFor(int(n), threads, [&](int i) { drawRow(std::size_t(i)); });
        for (std::size_t i = 0; i < n; ++i)
            power[i] += settings.sky * (skyShare[i] * patches.area[i]);
    }
    double putIn = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const float area = patches.area[i];
        if (!(area > 0))
            continue;
        unshot[i] = patches.emission[i] + patches.reflectance[i] * power[i] / area;
        out.radiosity[i] = unshot[i];
        out.arriving[i] = power[i] / area;
        putIn += double(area) * channelSum(unshot[i]);
    }
    // A shooter's row, where not yet drawn, is drawn with the rows of the next patches likely to
    // shoot after it (the most unshot energy without a row).
    const std::size_t batch = std::size_t(std::max(1, 2 * threads));
    auto drawRows = [&](std::size_t shooter) {
        std::vector<std::size_t> todo{shooter};
        std::vector<std::size_t> waiting;
        for (std::size_t i = 0; i < n; ++i)
            if (i != shooter && rows[i].empty() && channelSum(unshot[i]) > 0)
                waiting.push_back(i);
        const std::size_t more = std::min(batch - 1, waiting.size());
        std::partial_sort(waiting.begin(), waiting.begin() + std::ptrdiff_t(more), waiting.end(),
                          [&](std::size_t a, std::size_t b) {
                              const double ea = patches.area[a] * channelSum(unshot[a]),
                                           eb = patches.area[b] * channelSum(unshot[b]);
                              return ea != eb ? ea > eb : a < b;
                          });
        todo.insert(todo.end(), waiting.begin(), waiting.begin() + std::ptrdiff_t(more));
        parallelFor(int(todo.size()), threads, [&](int k) { drawRow(todo[std::size_t(k)]); });
    };
    const std::int64_t maxIterations =
        settings.maxIterations > 0 ? settings.maxIterations : std::int64_t(100 * n + 100);
    while (true) {
        std::size_t shooter = n;
        double best = 0, left = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double e = double(patches.area[i]) * channelSum(unshot[i]);
            left += e;
            if (e > best) {
                best = e;
                shooter = i;
            }
        }
        out.residual = putIn > 0 ? left / putIn : 0;
        if (shooter == n || out.residual <= settings.tolerance)
            break;
        if (out.iterations >= maxIterations) {
            out.converged = false;
            break;
        }
        if (rows[shooter].empty())
            drawRows(shooter);
        const std::vector<float>& row = rows[shooter];
        const Colour shot = unshot[shooter] * patches.area[shooter];
        unshot[shooter] = Colour(0);
        for (std::size_t j = 0; j < n; ++j) {
            if (row[j] == 0)
                continue;
            const Colour gained = patches.reflectance[j] * shot * (row[j] / patches.area[j]);
            unshot[j] += gained;
            out.radiosity[j] += gained;
            out.arriving[j] += shot * (row[j] / patches.area[j]);
        }
        ++out.iterations;
    }
    return out;
}

Scene radiosityScene(const Scene& scene, const RenderOptions& options, Stats& stats,
                     const Limits& limits) {
    StageTimer timer;
    const float patchSize = options.patchSize > 0 ? options.patchSize : automaticPatchSize(scene);
    const std::uint64_t count = patchCount(scene, patchSize);
    char size[32];
    std::snprintf(size, sizeof size, "%g", double(patchSize));
    // Each triangle is a patch at least: a larger patch size cannot bring those under the limit.
    if (const std::uint64_t triangles = scene.triangleCount(); triangles > limits.maxPatches)
        throw UsageError("radiosity: the scene's " + std::to_string(triangles) +
                         " triangles are a patch each at least, more than the limit of " +
                         std::to_string(limits.maxPatches) + "; raise --max-patches");
    if (count > limits.maxPatches) {
        const std::uint64_t clampedFrom = std::uint64_t(kMostCutsPerSide) * kMostCutsPerSide;
        const char* atLeast = count >= clampedFrom ? "at least " : "";
        const std::string message =
            "radiosity: patches of size " + std::string(size) + " would be " + atLeast +
            std::to_string(count) + ", more than the limit of " +
            std::to_string(limits.maxPatches) + "; raise render.patch_size or --max-patches";
        if (options.patchSize > 0 && options.patchSizeAt.line > 0)
            throw InputError(options.patchSizeAt, message);
        throw UsageError(message);
    }
    const std::uint64_t bytes = radiosityBytes(count) + patchMeshBytes(scene, patchSize);
    if (bytes > limits.maxMemoryBytes)
        throw UsageError("radiosity: " + std::to_string(count) + " patches would take about " +
                         std::to_string(bytes / kMiB + 1) + " MiB, more than the limit of " +
                         formatBytes(limits.maxMemoryBytes) + "; raise it with --max-memory");
    Patches patches = makePatches(scene, patchSize);
    RadiositySettings settings;
    settings.tolerance = options.radiosityTolerance;
    settings.threads = options.threads;
    settings.sky = options.background;
    const RadiositySolution solution = solveRadiosity(patches, settings);
    for (std::string& warning : nearLightWarnings(scene.lights, patches, patchSize))
        stats.warnings.push_back(std::move(warning));
    for (std::string& warning : twoSidedWarnings(scene))
        stats.warnings.push_back(std::move(warning));
    for (const Light& light : scene.lights)
        if (light.type == LightType::Ambient) {
            stats.warnings.push_back("radiosity: ambient lights are ignored; the interreflected "
                                     "light they stand for is computed");
            break;
        }
    for (std::string& warning : patches.scene.warnings)
        stats.warnings.push_back(std::move(warning));
    patches.scene.warnings.clear();
    char line[160];
    std::snprintf(
        line, sizeof line, "radiosity: %zu patches of size %s, %lld iterations, residual %.3g",
        patches.count(), size, static_cast<long long>(solution.iterations), solution.residual);
    stats.notes.emplace_back(line);
    if (!solution.converged) {
        std::snprintf(line, sizeof line,
                      "radiosity: stopped after %lld iterations with residual %.3g, above the "
                      "tolerance %g",
                      static_cast<long long>(solution.iterations), solution.residual,
                      double(options.radiosityTolerance));
        stats.warnings.emplace_back(line);
    }
    const std::vector<Colour> values = shownValues(patches, solution);
    std::vector<std::vector<Colour>> atVertices = vertexValues(patches, values);
    Scene shown = std::move(patches.scene);
    const std::vector<Material> sources = shown.materials;
    for (std::size_t m = 0; m < shown.meshes.size(); ++m) {
        Mesh& mesh = shown.meshes[m];
        mesh.radiosity = std::move(atVertices[m]);
        // Flat shading shows each patch's own value, the patches as facets: its corners are its
        // own, not shared with (and averaged over) its neighbours, across a hard edge too.
        if (mesh.shading.value_or(options.shading) == Shading::Flat) {
            unweldWithFaceNormals(mesh);
            for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
                for (const std::uint32_t corner : mesh.triangles[t])
                    mesh.radiosity[corner] = values[patches.firstPatch[m] + t];
        }
    }
    for (Material& material : shown.materials) {
        material.ka = material.kd = material.ke = Colour(0);
        if (!options.radiositySpecular)
            material.ks = Colour(0);
        const TextureMap holes = material.maps.alpha; // the rest lit the solution already
        material.maps = {};
        material.maps.alpha = holes;
    }
    addSurfaces(shown, sources);
    stats.addStage("radiosity", timer.ms());
    return shown;
}

} // namespace illum
