// Frame times of the z-buffer renderer at 1920x1080: the showcase, and a 1-million-triangle
// sphere field, at 1 and 2 threads. Run: ./build/bench/illum_bench
#include <benchmark/benchmark.h>

#include "illum.h"

namespace {

void renderFrame(benchmark::State& state, const char* file) {
    auto [scene, options] = illum::loadScene(std::string(ILLUM_SOURCE_DIR) + "/" + file);
    options.width = 1920;
    options.height = 1080;
    options.shading = illum::Shading::Phong;
    options.threads = int(state.range(0));
    for (auto _ : state) {
        illum::Stats stats;
        illum::Image image = illum::render(scene, options, stats);
        benchmark::DoNotOptimize(image.pixels.data());
    }
    state.counters["triangles"] = double(scene.triangleCount());
    state.counters["samples"] = options.samples;
}

void BM_Showcase(benchmark::State& state) {
    renderFrame(state, "scenes/showcase.json");
}
void BM_SphereField1M(benchmark::State& state) {
    renderFrame(state, "bench/scenes/sphere-field.json");
}

BENCHMARK(BM_Showcase)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SphereField1M)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
