add_library(illum
    core/error.cpp
    core/measure.cpp
    core/parallel.cpp
    core/stats.cpp
    image/compare.cpp
    image/png_writer.cpp
    image/text.cpp
    image/contact_sheet.cpp
    image/tone.cpp
    scene/camera.cpp
    scene/input_file.cpp
    scene/json_reader.cpp
    scene/mesh.cpp
    scene/mtl_loader.cpp
    scene/obj_loader.cpp
    scene/primitives.cpp
    scene/scene_loader.cpp
    scene/transform.cpp
    scene/triangulate.cpp
    shade/lighting.cpp
    shade/surface_shader.cpp
    raster/assemble.cpp
    raster/clip.cpp
    raster/rasterize.cpp
    raster/sample_pattern.cpp
    raster/setup.cpp
    raster/tile_renderer.cpp
    raster/vertex.cpp
    hsr/painter.cpp
    hsr/raycast.cpp
    hsr/scanline.cpp
    hsr/zbuffer.cpp
    ray/bvh.cpp
    shadow/shadow_maps.cpp
    shadow/shadow_rays.cpp
    render.cpp
    render_memory.cpp
    report/compare.cpp
    report/plot.cpp
    report/scaling.cpp
)
target_include_directories(illum PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(illum
    PUBLIC glm::glm nlohmann_json::nlohmann_json
    PRIVATE PNG::PNG Freetype::Freetype Threads::Threads illum_warnings illum_sanitizers)
target_link_libraries(illum INTERFACE illum_sanitizers)
