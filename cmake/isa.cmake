# illum_isa_variants(TARGET SOURCE): compiles SOURCE once per instruction set of core/isa.h,
# each into namespace illum::<set> (ILLUM_ISA_NAMESPACE) with its own flags, and adds the objects
# to TARGET, whose include directories and warnings they share. The caller chooses a variant at
# run time with hostIsa(). Floating point is never contracted into FMAs, so that each variant
# rounds exactly as the baseline does. Off x86, every variant is the baseline.
function(illum_isa_variants target source)
    get_filename_component(name ${source} NAME_WE)
    set(flags_baseline "")
    set(flags_avx2 "")
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
        set(flags_avx2 -mavx2)
    endif()
    foreach(isa baseline avx2)
        set(lib ${target}_${name}_${isa})
        add_library(${lib} OBJECT ${source})
        target_compile_definitions(${lib} PRIVATE ILLUM_ISA_NAMESPACE=${isa})
        target_compile_options(${lib} PRIVATE ${flags_${isa}} -ffp-contract=off)
        target_include_directories(${lib} PRIVATE
            $<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>)
        target_link_libraries(${lib} PRIVATE glm::glm illum_warnings illum_sanitizers)
        target_sources(${target} PRIVATE $<TARGET_OBJECTS:${lib}>)
    endforeach()
endfunction()
