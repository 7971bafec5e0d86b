add_library(illum
    core/comma_list.cpp
    core/error.cpp
    core/measure.cpp
    core/huge_pages.cpp
    core/isa.cpp
    core/parallel.cpp
    core/progress.cpp
    core/stats.cpp
    image/compare.cpp
    image/exr_writer.cpp
    image/image.cpp
    image/image_writer.cpp
    image/output_file.cpp
    image/picture.cpp
    image/png_writer.cpp
    image/text.cpp
    image/contact_sheet.cpp
    image/tone.cpp
    image/eye.cpp
    scene/camera.cpp
    scene/input_file.cpp
    scene/gltf1_upgrade.cpp
    scene/gltf_schema.cpp
    scene/gltf_loader.cpp
    scene/json_reader.cpp
    scene/load_budget.cpp
    scene/mesh.cpp
    scene/model_textures.cpp
    scene/mtl_loader.cpp
    scene/obj_loader.cpp
    scene/ply_loader.cpp
    scene/cut_out.cpp
    scene/primitives.cpp
    scene/scene_loader.cpp
    scene/transform.cpp
    scene/triangulate.cpp
    texture/image_file.cpp
    texture/sampler.cpp
    texture/texture.cpp
    shade/lighting.cpp
    shade/mapped_material.cpp
    shade/bump.cpp
    shade/ray_tree.cpp
    shade/surface_shader.cpp
    shade/terms.cpp
    shade/spot_sampling.cpp
    raster/assemble.cpp
    raster/clip.cpp
    raster/rasterize.cpp
    raster/sample_pattern.cpp
    raster/setup.cpp
    raster/tile_lists.cpp
    raster/tile_renderer.cpp
    raster/vertex.cpp
    gi/brdf.cpp
    gi/emitters.cpp
    gi/path_tracer.cpp
    gi/sampling.cpp
    gi/hemicube.cpp
    gi/light_power.cpp
    gi/patches.cpp
    gi/radiosity.cpp
    hsr/depth_sort.cpp
    hsr/painter.cpp
    hsr/raycast.cpp
    hsr/render_shading.cpp
    hsr/scanline.cpp
    hsr/zbuffer.cpp
    ray/bvh.cpp
    ray/bvh_build.cpp
    ray/camera_rays.cpp
    ray/pixel_footprint.cpp
    shadow/shadow_maps.cpp
    shadow/shadow_rays.cpp
    shadow/shadows.cpp
    shadow/soft_shadow_map.cpp
    render.cpp
    render_memory.cpp
    render_passes.cpp
    report/compare.cpp
    report/explain.cpp
    report/passes_sheet.cpp
    report/plot.cpp
    report/scaling.cpp
    report/vision_sheet.cpp
)
target_include_directories(illum PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The BVH's traversal, the rasteriser's lanes, the tiles' interpolation and pixel codes, once per instruction set (core/isa.h), chosen at
# run time.
include(${PROJECT_SOURCE_DIR}/cmake/isa.cmake)
illum_isa_variants(illum ray/bvh_traverse.cpp)
illum_isa_variants(illum image/clamped_codes.cpp)
illum_isa_variants(illum raster/box_lanes.cpp)
illum_isa_variants(illum raster/interpolate_lanes.cpp)
target_link_libraries(illum
    PUBLIC glm::glm nlohmann_json::nlohmann_json
    PRIVATE PNG::PNG JPEG::JPEG OpenEXR::OpenEXR Freetype::Freetype Threads::Threads illum_warnings illum_sanitizers)
target_link_libraries(illum INTERFACE illum_sanitizers)
# Debian's tinygltf is a shared library the sanitizers and fuzzers cannot see into: their builds
# compile its header's implementation into gltf_loader.cpp instead (docs/robustness.md).
if(ILLUM_SANITIZE OR ILLUM_FUZZ)
    set_source_files_properties(scene/gltf_loader.cpp PROPERTIES
        COMPILE_DEFINITIONS ILLUM_TINYGLTF_IMPLEMENTATION)
    target_include_directories(illum PRIVATE $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
else()
    target_link_libraries(illum PRIVATE TinyGLTF::TinyGLTF)
endif()
