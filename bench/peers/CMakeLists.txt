# illum_peers: illum beside Mesa's llvmpipe (OSMesa) and Intel Embree 3 on the same scene. Built
# only where Debian's libosmesa6-dev and libembree-dev are installed, and only when asked for:
#   cmake --build build --target illum_peers
add_executable(illum_peers EXCLUDE_FROM_ALL peers.cpp)
target_include_directories(illum_peers PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(illum_peers PRIVATE illum embree ${OSMESA_LIBRARY} illum_warnings)
target_compile_definitions(illum_peers PRIVATE ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
