cmake_minimum_required(VERSION 3.25)
project(illum VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(PNG 1.6 REQUIRED)
find_package(JPEG REQUIRED) # libjpeg-turbo, for JPEG textures
find_package(TinyGLTF 2.7 CONFIG REQUIRED) # glTF models; the sanitized builds compile its header
find_package(Freetype REQUIRED) # labels on contact sheets and plots
find_package(OpenEXR 3.1 CONFIG REQUIRED) # linear output, -o NAME.exr
find_package(Threads REQUIRED)

add_library(illum_warnings INTERFACE)
target_compile_options(illum_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

add_library(illum_sanitizers INTERFACE)
option(ILLUM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ILLUM_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; implies the sanitizers)" OFF)
if(ILLUM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ILLUM_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
if(ILLUM_SANITIZE OR ILLUM_FUZZ)
    # float-cast-overflow: GCC's -fsanitize=undefined leaves it out, and a NaN or huge coordinate
    # cast to a fixed-point screen position is exactly the bug a hostile input would find.
    set(sanitizers address,undefined,float-cast-overflow)
    target_compile_options(illum_sanitizers INTERFACE -fsanitize=${sanitizers}
                                                      -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(illum_sanitizers INTERFACE -fsanitize=${sanitizers})
endif()
if(ILLUM_FUZZ)
    # Coverage for libFuzzer in everything it reaches; only the fuzz targets link its main().
    target_compile_options(illum_sanitizers INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(src/illum)
add_subdirectory(apps/illum)

option(ILLUM_TESTS "Build the tests" ON)
if(ILLUM_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

# The fuzz targets: libFuzzer programs with ILLUM_FUZZ, otherwise replay programs that run saved
# inputs (tests/fuzz_regressions/) through the same code, as CTest tests.
add_subdirectory(fuzz)

option(ILLUM_BENCH "Build the benchmarks" ON)
if(ILLUM_BENCH)
    add_subdirectory(bench)
endif()
