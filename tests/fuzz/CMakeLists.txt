# Fuzz targets: each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput over one
# parser of untrusted input. Built two ways:
#  - with SHADERGRADE_FUZZ, as the libFuzzer program <name>_fuzz (`make fuzz`
#    runs each for a bounded time on corpus/<name>/);
#  - in every test build, as <name>_replay, which feeds each file of
#    corpus/<name>/ and regressions/<name>/ to the same function once, so that
#    an input that once crashed keeps being run by `make test`.
set(SG_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# The settings both forms of a target share.
function(sg_fuzz_common target libs)
  target_link_libraries(${target} PRIVATE ${libs})
  # Internal headers (glsl/source_text.hpp) are part of what is fuzzed.
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/harness/src)
  target_compile_options(${target} PRIVATE ${SHADERGRADE_WARNINGS})
  target_compile_definitions(${target} PRIVATE SHADERGRADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

# sg_fuzz_target(NAME LIBS lib...)
function(sg_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  set(source ${SG_FUZZ_DIR}/${name}_fuzz.cpp)
  if(SHADERGRADE_FUZZ)
    add_executable(${name}_fuzz ${source})
    sg_fuzz_common(${name}_fuzz "${ARG_LIBS}")
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  endif()
  if(SHADERGRADE_BUILD_TESTS)
    add_executable(${name}_replay ${source} ${SG_FUZZ_DIR}/replay_main.cpp)
    sg_fuzz_common(${name}_replay "${ARG_LIBS}")
    add_test(NAME fuzz-replay.${name}
             COMMAND ${name}_replay ${SG_FUZZ_DIR}/corpus/${name} ${SG_FUZZ_DIR}/regressions/${name})
    set_tests_properties(fuzz-replay.${name} PROPERTIES LABELS fuzz-replay)
  endif()
endfunction()

sg_fuzz_target(spec LIBS sg_spec)
sg_fuzz_target(archive LIBS sg_submissions)
sg_fuzz_target(glsl LIBS sg_glsl sg_spec)
sg_fuzz_target(image LIBS sg_image)
