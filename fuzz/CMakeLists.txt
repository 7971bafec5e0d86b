# One program per fuzz target. With ILLUM_FUZZ (clang) each links libFuzzer's main and fuzzes;
# otherwise each links replay_main.cpp and runs the files it is given once, through the same
# code, which is how CTest replays the crashers kept in tests/fuzz_regressions/<target>/.
set(illum_fuzz_targets scene obj mtl render ply image)
# The folders each target replays: a scene that breaks the loader reaches the renderer first.
set(illum_replay_scene scene)
set(illum_replay_obj obj)
set(illum_replay_mtl mtl)
set(illum_replay_render render scene)
set(illum_replay_ply ply)
set(illum_replay_image image)
foreach(name IN LISTS illum_fuzz_targets)
    if(ILLUM_FUZZ)
        add_executable(${name}_fuzz ${name}_fuzz.cpp fuzz_support.cpp)
        target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    else()
        add_executable(${name}_fuzz ${name}_fuzz.cpp fuzz_support.cpp replay_main.cpp)
    endif()
    target_link_libraries(${name}_fuzz PRIVATE illum illum_warnings)
    if(ILLUM_TESTS AND NOT ILLUM_FUZZ)
        set(folders)
        foreach(folder IN LISTS illum_replay_${name})
            # git keeps no empty folder: one whose target has found nothing yet may be absent.
            if(EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz_regressions/${folder})
                list(APPEND folders ${PROJECT_SOURCE_DIR}/tests/fuzz_regressions/${folder})
            endif()
        endforeach()
        # And its seeds, where illum keeps its own: the target's checks then run in every build.
        if(EXISTS ${PROJECT_SOURCE_DIR}/fuzz/seeds/${name})
            list(APPEND folders ${PROJECT_SOURCE_DIR}/fuzz/seeds/${name})
        endif()
        add_test(NAME FuzzRegressions.${name} COMMAND ${name}_fuzz ${folders})
    endif()
endforeach()
