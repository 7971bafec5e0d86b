find_package(CLI11 2.1 CONFIG REQUIRED)
add_executable(illum_cli main.cpp scene_flags.cpp render_command.cpp compare_command.cpp
                         explain_command.cpp bench_command.cpp)
set_target_properties(illum_cli PROPERTIES OUTPUT_NAME illum RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(illum_cli PRIVATE illum CLI11::CLI11 illum_warnings)
