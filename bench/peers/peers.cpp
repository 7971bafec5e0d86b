// illum beside its peers, on the same scene in one run: the z-buffer against Mesa's llvmpipe
// (OpenGL through OSMesa: a GLSL pair computing illum's per-pixel Phong equation, and the fixed
// function for Gouraud + Blinn), and the ray caster's BVH against Intel Embree 3 (rtcIntersect1
// primary rays, rtcOccluded1 shadow rays, and the build). Each figure is the median of --frames
// timed runs after --warmup untimed ones; no file is read or written while the clock runs. The
// peers' images are checked against illum's by PSNR, so that both did the same work. With
// --cpu-time (one thread, rays only) each figure is the calling thread's CPU time instead of the
// wall's, which other processes on a loaded machine do not inflate.
// Run: ./build/bench/peers/illum_peers bench/scenes/peers-bunny.json --threads 1
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <embree3/rtcore.h>

#include "core/parallel.h"
#include "illum.h"
#include "image/compare.h"
#include "ray/bvh.h"
#include "ray/camera_rays.h"
#include "shade/lighting.h"

namespace {

using illum::Colour;
using illum::Image;

struct Args {
    std::string scene;
    std::string only; // "raster" or "rays": that half alone
    int threads = 1, warmup = 2, frames = 7;
    int width = 1920, height = 1080;
    bool cpuTime = false; // time this thread's CPU, not the wall
};

Args parseArgs(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto number = [&] {
            if (i + 1 >= argc)
                throw std::runtime_error(arg + " needs a number");
            return std::atoi(argv[++i]);
        };
        if (arg == "--threads")
            a.threads = number();
        else if (arg == "--frames")
            a.frames = number();
        else if (arg == "--warmup")
            a.warmup = number();
        else if (arg == "--width")
            a.width = number();
        else if (arg == "--height")
            a.height = number();
        else if (arg == "--only" && i + 1 < argc)
            a.only = argv[++i];
        else if (arg == "--cpu-time")
            a.cpuTime = true;
        else if (arg[0] != '-' && a.scene.empty())
            a.scene = arg;
        else
            throw std::runtime_error("usage: illum_peers SCENE.json [--threads N] [--frames N] "
                                     "[--warmup N] [--width N] [--height N] [--only raster|rays] "
                                     "[--cpu-time]");
    }
    // llvmpipe and a many-thread walk work on other threads, whose CPU time this one's misses.
    if (a.cpuTime && (a.threads != 1 || a.only != "rays"))
        throw std::runtime_error("--cpu-time needs --threads 1 --only rays");
    if (a.scene.empty() || a.threads < 1 || a.frames < 1 || a.warmup < 0)
        throw std::runtime_error("usage: illum_peers SCENE.json [--threads N] [--frames N] ...");
    return a;
}

double nowMs() {
    return std::chrono::duration<double, std::milli>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// The CPU time this thread has used, in ms.
double threadCpuMs() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

// The median wall time (--cpu-time: this thread's CPU time) of `frames` calls of `work`, after
// `warmup` untimed ones.
double medianMs(const Args& args, const std::function<void()>& work) {
    for (int i = 0; i < args.warmup; ++i)
        work();
    const auto clock = args.cpuTime ? threadCpuMs : nowMs;
    std::vector<double> times;
    for (int i = 0; i < args.frames; ++i) {
        const double start = clock();
        work();
        times.push_back(clock() - start);
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

// A picture's codes back in [0, 1]: both sides of a PSNR are 8-bit images.
Image fromCodes(const illum::Picture& picture) {
    Image out(picture.width, picture.height);
    for (std::size_t i = 0; i < picture.pixels.size(); ++i) {
        const illum::Rgb8 p = picture.pixels[i];
        out.pixels[i] = illum::Colour(p.r, p.g, p.b) / 255.0f;
    }
    return out;
}

void report(const char* what, double illumMs, double peerMs, const char* peer, double psnr) {
    std::printf("%-34s illum %9.2f ms   %-22s %9.2f ms   illum/peer %5.2f   PSNR %6.1f dB\n", what,
                illumMs, peer, peerMs, illumMs / peerMs, psnr);
}

// ---- OpenGL through OSMesa (llvmpipe) ----

const char* kVertexShader = R"(#version 120
attribute vec3 position;
attribute vec3 normal;
uniform mat4 clipFromWorld;
varying vec3 worldPosition;
varying vec3 worldNormal;
void main() {
    worldPosition = position;
    worldNormal = normal;
    gl_Position = clipFromWorld * vec4(position, 1.0);
}
)";

// illum's illuminate() for ambient, directional and point lights (shade/lighting.h): one-sided,
// no specular where N.L <= 0, f_att = min(1, 1 / (c1 + c2 d + c3 d^2)), R = 2 (N.L) N - L.
const char* kFragmentShader = R"(#version 120
const int kMaxLights = 8;
uniform vec3 unlit; // ke + ka Ia Od
uniform vec3 kdOd;
uniform vec3 ks;
uniform float shininess;
uniform int blinn;
uniform vec3 eye;
uniform int lightCount;
uniform int lightKind[kMaxLights]; // 0 directional, 1 point
uniform vec3 lightVector[kMaxLights]; // directional: the way it travels; point: position
uniform vec3 lightColour[kMaxLights];
uniform vec3 lightAttenuation[kMaxLights]; // c1, c2, c3; (1, 0, 0) for none
varying vec3 worldPosition;
varying vec3 worldNormal;
void main() {
    vec3 intensity = unlit;
    float normalLength = length(worldNormal);
    if (gl_FrontFacing && normalLength > 0.0) {
        vec3 n = worldNormal / normalLength;
        vec3 toViewer = normalize(eye - worldPosition);
        for (int i = 0; i < kMaxLights; ++i) {
            if (i >= lightCount)
                break;
            vec3 toLight;
            float falloff = 1.0;
            if (lightKind[i] == 0) {
                toLight = -lightVector[i];
            } else {
                vec3 offset = lightVector[i] - worldPosition;
                float d = length(offset);
                toLight = offset / d;
                vec3 c = lightAttenuation[i];
                float denominator = c.x + (c.y + c.z * d) * d;
                falloff = denominator > 1.0 ? 1.0 / denominator : 1.0;
            }
            float diffuse = max(0.0, dot(n, toLight));
            if (diffuse == 0.0)
                continue;
            float specular;
            if (blinn == 1) {
                vec3 h = toLight + toViewer;
                specular = length(h) == 0.0 ? 0.0 : pow(max(0.0, dot(n, normalize(h))), shininess);
            } else {
                vec3 r = 2.0 * dot(n, toLight) * n - toLight;
                specular = pow(max(0.0, dot(r, toViewer)), shininess);
            }
            intensity += falloff * lightColour[i] * (kdOd * diffuse + ks * specular);
        }
    }
    gl_FragColor = vec4(clamp(intensity, 0.0, 1.0), 1.0);
}
)";

GLuint compile(GLenum kind, const char* source) {
    GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("GLSL: ") + log);
    }
    return shader;
}

// One mesh in vertex buffers, drawn as indexed triangles.
struct GlMesh {
    GLuint positions = 0, normals = 0, indices = 0;
    GLsizei count = 0;
    int material = 0;
};

class OpenGl {
public:
    OpenGl(const illum::Scene& scene, int width, int height)
        : m_scene(scene), m_width(width), m_height(height) {
        m_context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        if (!m_context)
            throw std::runtime_error("OSMesaCreateContextExt failed");
        m_pixels.resize(std::size_t(width) * height * 4);
        if (!OSMesaMakeCurrent(m_context, m_pixels.data(), GL_UNSIGNED_BYTE, width, height))
            throw std::runtime_error("OSMesaMakeCurrent failed");
        OSMesaPixelStore(OSMESA_Y_UP, 0); // row 0 at the top, as illum's images
        m_program = glCreateProgram();
        glAttachShader(m_program, compile(GL_VERTEX_SHADER, kVertexShader));
        glAttachShader(m_program, compile(GL_FRAGMENT_SHADER, kFragmentShader));
        glBindAttribLocation(m_program, 0, "position");
        glBindAttribLocation(m_program, 1, "normal");
        glLinkProgram(m_program);
        GLint ok = 0;
        glGetProgramiv(m_program, GL_LINK_STATUS, &ok);
        if (!ok)
            throw std::runtime_error("GLSL program does not link");
        for (const illum::Mesh& mesh : scene.meshes) {
            GlMesh& m = m_meshes.emplace_back();
            m.material = mesh.material;
            m.count = GLsizei(mesh.triangles.size() * 3);
            glGenBuffers(1, &m.positions);
            glBindBuffer(GL_ARRAY_BUFFER, m.positions);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.positions.size() * sizeof(float) * 3),
                         mesh.positions.data(), GL_STATIC_DRAW);
            glGenBuffers(1, &m.normals);
            glBindBuffer(GL_ARRAY_BUFFER, m.normals);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.normals.size() * sizeof(float) * 3),
                         mesh.normals.data(), GL_STATIC_DRAW);
            glGenBuffers(1, &m.indices);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                         GLsizeiptr(mesh.triangles.size() * sizeof(std::uint32_t) * 3),
                         mesh.triangles.data(), GL_STATIC_DRAW);
        }
        glViewport(0, 0, width, height);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        const illum::Camera& camera = scene.camera;
        m_clipFromWorld =
            camera.clipFromCamera(float(width) / float(height)) * camera.cameraFromWorld();
    }
    ~OpenGl() { OSMesaDestroyContext(m_context); }
    void setBackground(Colour background) {
        m_background = glm::clamp(background, Colour(0), Colour(1));
        glClearColor(m_background.r, m_background.g, m_background.b, 1);
    }

    // Per-pixel Phong (or Blinn) in GLSL: the frame, finished.
    void drawGlsl(illum::SpecularModel model) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(m_program);
        auto at = [&](const char* name) { return glGetUniformLocation(m_program, name); };
        auto atIndex = [&](const char* name, int i) {
            char element[64];
            std::snprintf(element, sizeof element, "%s[%d]", name, i);
            return glGetUniformLocation(m_program, element);
        };
        glUniformMatrix4fv(at("clipFromWorld"), 1, GL_FALSE, &m_clipFromWorld[0][0]);
        glUniform3fv(at("eye"), 1, &m_scene.camera.eye[0]);
        glUniform1i(at("blinn"), model == illum::SpecularModel::Blinn);
        int count = 0;
        for (const illum::Light& light : m_scene.lights) {
            if (light.type == illum::LightType::Ambient)
                continue;
            const int i = count++;
            const bool point = light.type == illum::LightType::Point;
            glUniform1i(atIndex("lightKind", i), point ? 1 : 0);
            glUniform3fv(atIndex("lightVector", i), 1,
                         point ? &light.position[0] : &light.direction[0]);
            glUniform3fv(atIndex("lightColour", i), 1, &light.colour[0]);
            glm::vec3 c = attenuationOf(light);
            glUniform3fv(atIndex("lightAttenuation", i), 1, &c[0]);
        }
        glUniform1i(at("lightCount"), count);
        glEnableVertexAttribArray(0);
        glEnableVertexAttribArray(1);
        for (const GlMesh& m : m_meshes) {
            const illum::Material& material = m_scene.materials[std::size_t(m.material)];
            const Colour unlit = illum::emissiveAndAmbient(material, m_scene.lights);
            const Colour kdOd = material.kd * material.colour;
            glUniform3fv(at("unlit"), 1, &unlit[0]);
            glUniform3fv(at("kdOd"), 1, &kdOd[0]);
            glUniform3fv(at("ks"), 1, &material.ks[0]);
            glUniform1f(at("shininess"), material.shininess);
            glBindBuffer(GL_ARRAY_BUFFER, m.positions);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
            glBindBuffer(GL_ARRAY_BUFFER, m.normals);
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices);
            glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
        }
        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
        glUseProgram(0);
        glFinish();
    }

    // Gouraud + Blinn by the fixed function: GL's lighting is the lecture's equation with
    // H = normalize(L + V) (a local viewer), no specular where N.L <= 0, one-sided.
    void drawFixedFunction() {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        const illum::Matrix4 view = m_scene.camera.cameraFromWorld();
        const illum::Matrix4 projection =
            m_scene.camera.clipFromCamera(float(m_width) / float(m_height));
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(&projection[0][0]);
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixf(&view[0][0]); // lights are placed in world space, through the view
        glEnable(GL_LIGHTING);
        glShadeModel(GL_SMOOTH);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        const float black[4] = {0, 0, 0, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black); // the ambient term goes in as emission
        int count = 0;
        for (const illum::Light& light : m_scene.lights) {
            if (light.type == illum::LightType::Ambient)
                continue;
            const GLenum id = GLenum(GL_LIGHT0 + count++);
            glEnable(id);
            const bool point = light.type == illum::LightType::Point;
            const float position[4] = {point ? light.position.x : -light.direction.x,
                                       point ? light.position.y : -light.direction.y,
                                       point ? light.position.z : -light.direction.z,
                                       point ? 1.0f : 0.0f};
            glLightfv(id, GL_POSITION, position);
            const float colour[4] = {light.colour.r, light.colour.g, light.colour.b, 1};
            glLightfv(id, GL_AMBIENT, black);
            glLightfv(id, GL_DIFFUSE, colour);
            glLightfv(id, GL_SPECULAR, colour);
            const glm::vec3 c = attenuationOf(light);
            glLightf(id, GL_CONSTANT_ATTENUATION, c.x);
            glLightf(id, GL_LINEAR_ATTENUATION, c.y);
            glLightf(id, GL_QUADRATIC_ATTENUATION, c.z);
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        for (const GlMesh& m : m_meshes) {
            const illum::Material& material = m_scene.materials[std::size_t(m.material)];
            const Colour unlit = illum::emissiveAndAmbient(material, m_scene.lights);
            const Colour kdOd = material.kd * material.colour;
            const float emission[4] = {unlit.r, unlit.g, unlit.b, 1};
            const float diffuse[4] = {kdOd.r, kdOd.g, kdOd.b, 1};
            const float specular[4] = {material.ks.r, material.ks.g, material.ks.b, 1};
            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
            glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, std::min(128.0f, material.shininess));
            glBindBuffer(GL_ARRAY_BUFFER, m.positions);
            glVertexPointer(3, GL_FLOAT, 0, nullptr);
            glBindBuffer(GL_ARRAY_BUFFER, m.normals);
            glNormalPointer(GL_FLOAT, 0, nullptr);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices);
            glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
        }
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_NORMAL_ARRAY);
        glDisable(GL_LIGHTING);
        glFinish();
    }

    Image image() const {
        Image out(m_width, m_height);
        for (std::size_t i = 0; i < out.pixels.size(); ++i)
            out.pixels[i] =
                Colour(m_pixels[4 * i], m_pixels[4 * i + 1], m_pixels[4 * i + 2]) / 255.0f;
        return out;
    }

private:
    static glm::vec3 attenuationOf(const illum::Light& light) {
        switch (light.attenuation.kind) {
        case illum::Attenuation::Kind::Polynomial: return light.attenuation.coefficients;
        case illum::Attenuation::Kind::InverseSquare: return {0, 0, 1};
        default: return {1, 0, 0};
        }
    }

    const illum::Scene& m_scene;
    int m_width, m_height;
    OSMesaContext m_context = nullptr;
    std::vector<unsigned char> m_pixels;
    GLuint m_program = 0;
    std::vector<GlMesh> m_meshes;
    illum::Matrix4 m_clipFromWorld{1};
    Colour m_background{0};
};

// ---- Rays: illum's BVH and Embree, the same rays ----

// A ray cast: the hit's mesh and triangle (or mesh -1), and its distance.
struct Cast {
    std::int32_t mesh = -1;
    std::uint32_t triangle = 0;
    float t = 0;
};

// What both casts are checked by: a grey per pixel from the hit triangle's facing to the light
// (its geometric normal) and whether the shadow ray got through.
Image castImage(const illum::Scene& scene, const std::vector<Cast>& casts,
                const std::vector<char>& lit, const std::vector<illum::Ray>& shadowRays,
                const std::vector<std::size_t>& shadowPixel, int width, int height) {
    Image out(width, height);
    for (std::size_t i = 0; i < casts.size(); ++i)
        if (casts[i].mesh >= 0)
            out.pixels[i] = Colour(0.2f);
    for (std::size_t s = 0; s < shadowRays.size(); ++s) {
        const Cast& c = casts[shadowPixel[s]];
        const illum::Mesh& mesh = scene.meshes[std::size_t(c.mesh)];
        const auto& t = mesh.triangles[c.triangle];
        const illum::Vector3 n =
            glm::normalize(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                      mesh.positions[t[2]] - mesh.positions[t[0]]));
        const float facing = std::abs(glm::dot(n, glm::normalize(shadowRays[s].direction)));
        out.pixels[shadowPixel[s]] += Colour(lit[s] ? 0.8f * facing : 0.0f);
    }
    return out;
}

void rtcCheck(RTCDevice device, const char* what) {
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
        throw std::runtime_error(std::string("Embree: ") + what);
}

class Embree {
public:
    Embree(const illum::Scene& scene, int threads) {
        const std::string config = "threads=" + std::to_string(threads);
        m_device = rtcNewDevice(config.c_str());
        if (!m_device)
            throw std::runtime_error("rtcNewDevice failed");
        m_scene = build(scene);
    }
    ~Embree() {
        rtcReleaseScene(m_scene);
        rtcReleaseDevice(m_device);
    }
    // A scene of every mesh (geometry id = mesh index), committed: Embree's default build.
    RTCScene build(const illum::Scene& scene) const {
        RTCScene s = rtcNewScene(m_device);
        for (const illum::Mesh& mesh : scene.meshes) {
            RTCGeometry g = rtcNewGeometry(m_device, RTC_GEOMETRY_TYPE_TRIANGLE);
            rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                       mesh.positions.data(), 0, sizeof(illum::Point3),
                                       mesh.positions.size());
            rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                       mesh.triangles.data(), 0, sizeof(mesh.triangles[0]),
                                       mesh.triangles.size());
            rtcCommitGeometry(g);
            rtcAttachGeometry(s, g);
            rtcReleaseGeometry(g);
        }
        rtcCommitScene(s);
        rtcCheck(m_device, "scene build");
        return s;
    }
    RTCScene scene() const { return m_scene; }
    RTCDevice device() const { return m_device; }

private:
    RTCDevice m_device = nullptr;
    RTCScene m_scene = nullptr;
};

// Rows of the image in bands, over `threads` threads by illum's parallelFor.
template <class Body> void forBands(std::size_t count, int threads, Body body) {
    constexpr std::size_t kBand = 4096;
    const int bands = int((count + kBand - 1) / kBand);
    illum::parallelFor(bands, threads, [&](int b) {
        const std::size_t end = std::min(count, std::size_t(b + 1) * kBand);
        for (std::size_t i = std::size_t(b) * kBand; i < end; ++i)
            body(i);
    });
}

void compareRays(const Args& args, const illum::Scene& scene) {
    const int width = args.width, height = args.height;
    const std::size_t pixels = std::size_t(width) * height;
    // The first point or directional light casts the shadows.
    const illum::Light* light = nullptr;
    for (const illum::Light& l : scene.lights)
        if (l.type == illum::LightType::Point || l.type == illum::LightType::Directional) {
            light = &l;
            break;
        }
    const illum::CameraRays camera(scene.camera, width, height);
    std::vector<illum::PrimaryRay> primary(pixels);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            primary[std::size_t(y) * width + x] = camera.at(float(x) + 0.5f, float(y) + 0.5f);
    const illum::Bounds bounds = scene.bounds();
    const float offset = 1e-4f * glm::length(bounds.hi - bounds.lo);

    // Shadow rays from illum's hits (both sides then cast these same rays).
    auto shadowRaysOf = [&](const std::vector<Cast>& casts, std::vector<illum::Ray>& rays,
                            std::vector<float>& ends, std::vector<std::size_t>& pixel) {
        rays.clear();
        ends.clear();
        pixel.clear();
        for (std::size_t i = 0; i < pixels; ++i) {
            if (casts[i].mesh < 0 || !light)
                continue;
            const illum::Point3 p = primary[i].ray.origin + casts[i].t * primary[i].ray.direction;
            if (light->type == illum::LightType::Point) {
                rays.push_back({p, light->position - p});
                ends.push_back(1);
            } else {
                rays.push_back({p, -light->direction});
                ends.push_back(1e30f);
            }
            pixel.push_back(i);
        }
    };

    std::printf("\nray casting: %zu primary rays, one shadow ray per hit toward the first light\n",
                pixels);
    // illum
    // Both builds on --threads threads (Embree's device has threads=N).
    double illumBuild = medianMs(args, [&] { illum::Bvh bvh(scene, args.threads); });
    const illum::Bvh bvh(scene, args.threads);
    std::vector<Cast> illumCasts(pixels);
    const double illumPrimary = medianMs(args, [&] {
        forBands(pixels, args.threads, [&](std::size_t i) {
            const auto hit = bvh.intersect(primary[i].ray, primary[i].tMin, primary[i].tMax);
            illumCasts[i] = hit ? Cast{hit->mesh, hit->triangle, hit->t} : Cast{};
        });
    });
    std::vector<illum::Ray> shadowRays;
    std::vector<float> ends;
    std::vector<std::size_t> shadowPixel;
    shadowRaysOf(illumCasts, shadowRays, ends, shadowPixel);
    std::vector<char> illumLit(shadowRays.size()), embreeLit(shadowRays.size());
    const double illumShadow = medianMs(args, [&] {
        forBands(shadowRays.size(), args.threads, [&](std::size_t s) {
            illumLit[s] = !bvh.occluded(shadowRays[s], offset, ends[s]);
        });
    });

    // Embree
    Embree embree(scene, args.threads);
    const double embreeBuild = medianMs(args, [&] { rtcReleaseScene(embree.build(scene)); });
    std::vector<Cast> embreeCasts(pixels);
    const double embreePrimary = medianMs(args, [&] {
        forBands(pixels, args.threads, [&](std::size_t i) {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            RTCRayHit rh{};
            const illum::Ray& r = primary[i].ray;
            rh.ray = {r.origin.x,
                      r.origin.y,
                      r.origin.z,
                      primary[i].tMin,
                      r.direction.x,
                      r.direction.y,
                      r.direction.z,
                      0,
                      primary[i].tMax,
                      0xffffffffu,
                      0,
                      0};
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(embree.scene(), &context, &rh);
            embreeCasts[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID
                                 ? Cast{}
                                 : Cast{std::int32_t(rh.hit.geomID), rh.hit.primID, rh.ray.tfar};
        });
    });
    const double embreeShadow = medianMs(args, [&] {
        forBands(shadowRays.size(), args.threads, [&](std::size_t s) {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            const illum::Ray& r = shadowRays[s];
            RTCRay ray{r.origin.x,
                       r.origin.y,
                       r.origin.z,
                       offset,
                       r.direction.x,
                       r.direction.y,
                       r.direction.z,
                       0,
                       ends[s],
                       0xffffffffu,
                       0,
                       0};
            rtcOccluded1(embree.scene(), &context, &ray);
            embreeLit[s] = ray.tfar >= 0; // -inf where occluded
        });
    });

    const Image illumImage =
        castImage(scene, illumCasts, illumLit, shadowRays, shadowPixel, width, height);
    const Image embreeImage =
        castImage(scene, embreeCasts, embreeLit, shadowRays, shadowPixel, width, height);
    const double psnr = illum::psnr(illumImage, embreeImage);
    std::size_t sameHits = 0;
    for (std::size_t i = 0; i < pixels; ++i)
        sameHits += illumCasts[i].mesh == embreeCasts[i].mesh &&
                    (illumCasts[i].mesh < 0 || illumCasts[i].triangle == embreeCasts[i].triangle);
    report("BVH build", illumBuild, embreeBuild, "Embree commit", psnr);
    report("primary rays", illumPrimary, embreePrimary, "Embree rtcIntersect1", psnr);
    report("shadow rays", illumShadow, embreeShadow, "Embree rtcOccluded1", psnr);
    std::printf("  Mrays/s primary: illum %.2f, Embree %.2f;  shadow (%zu rays): illum %.2f, "
                "Embree %.2f;  same triangle hit at %.4f%% of pixels\n",
                double(pixels) / illumPrimary / 1e3, double(pixels) / embreePrimary / 1e3,
                shadowRays.size(), double(shadowRays.size()) / illumShadow / 1e3,
                double(shadowRays.size()) / embreeShadow / 1e3,
                100.0 * double(sameHits) / double(pixels));
}

void compareRaster(const Args& args, const illum::Scene& scene, illum::RenderOptions options) {
    options.width = args.width;
    options.height = args.height;
    options.threads = args.threads;
    options.samples = 1;
    options.hsr = illum::Hsr::ZBuffer;
    options.shadows = illum::Shadows::None;
    options.tone = illum::Tone::Clamp;
    OpenGl gl(scene, args.width, args.height);
    gl.setBackground(options.background);
    std::printf("\nz-buffer, %dx%d, 1 sample\n", args.width, args.height);
    struct Case {
        const char* name;
        illum::Shading shading;
        illum::SpecularModel specular;
        bool glsl;
        const char* peer;
    };
    const Case cases[] = {
        {"Phong shading, Phong specular", illum::Shading::Phong, illum::SpecularModel::Phong, true,
         "llvmpipe GLSL"},
        {"Gouraud shading, Blinn specular", illum::Shading::Gouraud, illum::SpecularModel::Blinn,
         false, "llvmpipe fixed func."},
    };
    for (const Case& c : cases) {
        options.shading = c.shading;
        options.specular = c.specular;
        // illum's 8-bit picture and its front end's arrays, kept from one frame to the next as
        // llvmpipe keeps its frame and its buffers.
        illum::Picture picture;
        illum::FrameStorage storage;
        const double illumMs = medianMs(args, [&] {
            illum::Stats stats;
            illum::renderPicture(scene, options, picture, storage, stats);
        });
        const double peerMs = medianMs(args, [&] {
            if (c.glsl)
                gl.drawGlsl(c.specular);
            else
                gl.drawFixedFunction();
        });
        const double psnr = illum::psnr(fromCodes(picture), gl.image());
        report(c.name, illumMs, peerMs, c.peer, psnr);
    }
}

// The peers draw ambient, directional and point lights, one sample, linear display, no
// per-object shading, specular, texture or ray-traced material; anything else would not be the
// same picture.
void checkComparable(const illum::Scene& scene, const illum::RenderOptions& options) {
    for (const illum::Light& light : scene.lights)
        if (light.type == illum::LightType::Spot || light.type == illum::LightType::Area)
            throw std::runtime_error(
                "bench/peers draws ambient, directional and point lights only");
    for (const illum::Material& m : scene.materials)
        if (m.maps.any() || m.maps.alpha || m.tracesRays() || m.specular)
            throw std::runtime_error("bench/peers draws untextured, unreflecting materials only");
    for (const illum::Mesh& m : scene.meshes)
        if (m.shading)
            throw std::runtime_error("bench/peers: no per-object shading");
    if (scene.fog || options.display != illum::Display::Linear)
        throw std::runtime_error("bench/peers: no fog, a linear display");
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Args args = parseArgs(argc, argv);
        // llvmpipe reads its thread count when the first context is made.
        setenv("LP_NUM_THREADS", std::to_string(args.threads).c_str(), 1);
        illum::Limits limits;
        limits.allowedFolders.push_back(std::string(ILLUM_SOURCE_DIR) + "/scenes/models");
        auto [scene, options] = illum::loadScene(args.scene, limits);
        checkComparable(scene, options);
        std::printf("%s: %zu triangles, %d thread(s), median of %d frames after %d warm-up\n",
                    args.scene.c_str(), scene.triangleCount(), args.threads, args.frames,
                    args.warmup);
        std::fflush(stdout);
        if (args.only != "rays")
            compareRaster(args, scene, options);
        if (args.only != "raster")
            compareRays(args, scene);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum_peers: %s\n", e.what());
        return 1;
    }
}
