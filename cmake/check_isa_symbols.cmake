# The test that a variant of cmake/isa.cmake shares no code with the other variants: every
# symbol its objects define for the linker (global or weak) is in its namespace illum::<ISA>,
# except data that is the same bytes whatever the instruction set (the type descriptors that
# UBSan's -fsanitize=function emits, the personality routine's pointer DW.ref.*) and libstdc++'s
# <experimental/simd> internals instantiated for this variant's flags, which carry the flags in
# their names (_MachineFlagsTemplate<...>), so no other instruction set's code can share them
# (an unoptimised build leaves them out of line: _S_fma under -mfma). Any other
# global or weak definition is an inline function or template that baseline code may instantiate
# too, of which the linker keeps one copy for all callers, perhaps the one that needs AVX2.
#   cmake -DNM=nm -DISA=avx2 -DOBJECTS=a.o;b.o -P cmake/check_isa_symbols.cmake
foreach(var NM ISA OBJECTS)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "check_isa_symbols: -D${var}= is missing")
    endif()
endforeach()
execute_process(COMMAND ${NM} -C -g --defined-only ${OBJECTS}
    OUTPUT_VARIABLE listing RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "check_isa_symbols: ${NM} failed on ${OBJECTS}")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(own 0)
set(shared "")
foreach(line IN LISTS lines)
    # "ADDRESS TYPE NAME": TYPE T or W is code, anything else data.
    if(NOT line MATCHES "^[0-9a-fA-F]+ ([A-Za-z]) (.*)$")
        continue() # an object's header line, or blank
    endif()
    set(kind ${CMAKE_MATCH_1})
    set(symbol "${CMAKE_MATCH_2}")
    string(FIND "${symbol}" "illum::${ISA}::" at)
    if(at EQUAL 0)
        math(EXPR own "${own} + 1")
    elseif(NOT kind MATCHES "^[TWi]$" AND symbol MATCHES "^(typeinfo for |typeinfo name for |DW[.]ref[.])")
        continue()
    elseif(symbol MATCHES "^[^(]*std::experimental::parallelism_v2::_Simd[A-Za-z]*<.*_MachineFlagsTemplate<")
        continue()
    else()
        string(APPEND shared "\n  ${kind} ${symbol}")
    endif()
endforeach()
if(shared)
    message(FATAL_ERROR "the ${ISA} variant defines symbols outside illum::${ISA} that other "
                        "code may share (core/isa.h): pass raw pointers and counts instead${shared}")
endif()
if(own EQUAL 0)
    message(FATAL_ERROR "no symbol of illum::${ISA} in ${OBJECTS}: is this the right object?")
endif()
message(STATUS "the ${ISA} variant's ${own} symbols are all in illum::${ISA}")
