find_package(GTest 1.12 CONFIG REQUIRED)
include(GoogleTest)

# One test binary; each *_test.cpp mirrors a file or stage of src/illum.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(illum_tests ${test_sources} test_util.cpp heap_counter.cpp)
# PNG::PNG, OpenEXR::OpenEXR: the writers' tests read back what illum wrote (illum links them
# privately).
target_link_libraries(illum_tests PRIVATE illum GTest::gtest_main GTest::gmock PNG::PNG OpenEXR::OpenEXR
    illum_warnings)
target_compile_definitions(illum_tests PRIVATE
    ILLUM_CLI="$<TARGET_FILE:illum_cli>"
    ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(illum_tests illum_cli)
gtest_discover_tests(illum_tests DISCOVERY_TIMEOUT 60)

# Each per-ISA variant (cmake/isa.cmake) shares no inline function with the other variants: its
# objects define no global or weak symbol outside its own namespace.
get_property(isa_variants GLOBAL PROPERTY ILLUM_ISA_VARIANTS)
foreach(variant IN LISTS isa_variants)
    get_target_property(isa ${variant} ILLUM_ISA)
    add_test(NAME IsaSymbols.${variant}
        COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DISA=${isa}
            "-DOBJECTS=$<TARGET_OBJECTS:${variant}>"
            -P ${PROJECT_SOURCE_DIR}/cmake/check_isa_symbols.cmake)
endforeach()
