find_package(benchmark 1.7 CONFIG REQUIRED)
add_executable(illum_bench render_bench.cpp)
target_link_libraries(illum_bench PRIVATE illum benchmark::benchmark illum_warnings)
target_compile_definitions(illum_bench PRIVATE ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The side-by-side benchmark against llvmpipe and Embree (bench/peers/README.md), where both
# are installed; never needed by the default build.
find_package(embree 3 CONFIG QUIET)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSMESA_LIBRARY OSMesa)
if(embree_FOUND AND OSMESA_INCLUDE_DIR AND OSMESA_LIBRARY)
    add_subdirectory(peers)
endif()
