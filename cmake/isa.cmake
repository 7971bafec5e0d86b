# illum_isa_variants(TARGET SOURCE): compiles SOURCE once per instruction set of core/isa.h,
# each into namespace illum::<set> (ILLUM_ISA_NAMESPACE) with its own flags, and adds the objects
# to TARGET, whose include directories and warnings they share, and whose position independence
# (a shared library, or POSITION_INDEPENDENT_CODE set on TARGET before this call). The caller
# chooses a variant at run time with hostIsa(). Floating point is never contracted into FMAs, so
# that each variant rounds exactly as the baseline does, except where a source asks for one by
# name (the BVH's slab test, whose boxes are padded for it; never a hit's arithmetic). Off x86, every variant is the baseline.
#
# A Debug build compiles the variants at -Og, not -O0: at -O0, <experimental/simd> leaves inline
# functions out of line whose names carry no instruction set (its broadcasts' lambdas, size()),
# which the linker could share between the variants. Each variant other than the baseline is
# listed in the global property ILLUM_ISA_VARIANTS, its set in its ILLUM_ISA property, for
# tests/CMakeLists.txt's check of its symbols (cmake/check_isa_symbols.cmake).
function(illum_isa_variants target source)
    get_filename_component(name ${source} NAME_WE)
    set(flags_baseline "")
    set(flags_avx2 "")
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
        set(flags_avx2 -mavx2 -mfma)
    endif()
    get_target_property(type ${target} TYPE)
    get_target_property(pic ${target} POSITION_INDEPENDENT_CODE)
    if(type STREQUAL "SHARED_LIBRARY" OR type STREQUAL "MODULE_LIBRARY")
        set(pic ON)
    endif()
    foreach(isa baseline avx2)
        set(lib ${target}_${name}_${isa})
        add_library(${lib} OBJECT ${source})
        target_compile_definitions(${lib} PRIVATE ILLUM_ISA_NAMESPACE=${isa})
        target_compile_options(${lib} PRIVATE ${flags_${isa}} -ffp-contract=off
            $<$<CONFIG:Debug>:-Og>)
        target_include_directories(${lib} PRIVATE
            $<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>)
        target_link_libraries(${lib} PRIVATE glm::glm illum_warnings illum_sanitizers)
        if(pic)
            set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
        endif()
        target_sources(${target} PRIVATE $<TARGET_OBJECTS:${lib}>)
        if(NOT isa STREQUAL "baseline")
            set_target_properties(${lib} PROPERTIES ILLUM_ISA ${isa})
            set_property(GLOBAL APPEND PROPERTY ILLUM_ISA_VARIANTS ${lib})
        endif()
    endforeach()
endfunction()
