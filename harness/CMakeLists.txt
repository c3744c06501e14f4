# The pipeline is a set of small libraries, one per module in src/<module>/;
# the `shadergrade` command is a thin driver over them. A module's unit test
# sits beside its source as <name>_test.cpp and builds into the module's own
# test binary (sg_<module>_tests), so each module is built and tested alone.

set(SHADERGRADE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(SHADERGRADE_WERROR)
  list(APPEND SHADERGRADE_WARNINGS -Werror)
endif()
set(SHADERGRADE_WARNINGS ${SHADERGRADE_WARNINGS} PARENT_SCOPE)

# sg_module(NAME DEPS dep... TEST_DEPS dep...)
function(sg_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;TEST_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  set(tests ${sources})
  list(FILTER sources EXCLUDE REGEX "_test\\.cpp$")
  list(FILTER tests INCLUDE REGEX "_test\\.cpp$")
  add_library(sg_${name} STATIC ${sources})
  target_include_directories(sg_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(sg_${name} PUBLIC ${ARG_DEPS})
  target_compile_options(sg_${name} PRIVATE ${SHADERGRADE_WARNINGS})
  target_compile_definitions(sg_${name} PRIVATE SHADERGRADE_VERSION="${PROJECT_VERSION}")
  if(SHADERGRADE_BUILD_TESTS AND tests)
    add_executable(sg_${name}_tests ${tests})
    # tests/support: what the unit and end-to-end tests share (temp folders,
    # the archive writer).
    target_include_directories(sg_${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                        ${PROJECT_SOURCE_DIR}/tests/support)
    target_link_libraries(sg_${name}_tests PRIVATE sg_${name} ${ARG_TEST_DEPS}
                          GTest::gtest GTest::gtest_main)
    target_compile_options(sg_${name}_tests PRIVATE ${SHADERGRADE_WARNINGS})
    target_compile_definitions(sg_${name}_tests PRIVATE
      SHADERGRADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(sg_${name}_tests DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         PROPERTIES LABELS unit)
  endif()
endfunction()

sg_module(core DEPS PkgConfig::XXHASH ${CMAKE_DL_LIBS} Threads::Threads)
sg_module(protocol DEPS nlohmann_json::nlohmann_json)
sg_module(submissions DEPS sg_core ${CMAKE_DL_LIBS} TEST_DEPS PkgConfig::ARCHIVE)
# Reading and writing archives lives in a plugin that sg_submissions opens on
# first use (src/submissions/archive_plugin.hpp): linked directly, libarchive
# and its nine libraries cost every process 2 ms at start-up. The plugin has
# its own copy of submissions.cpp (the names it sorts archives by) and links
# sg_core statically, which is therefore built as PIC.
set_target_properties(sg_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(shadergrade_archive MODULE src/archive/archive.cpp src/archive/zip_writer.cpp
                                       src/archive/archive_plugin.cpp
                                       src/submissions/submissions.cpp)
target_include_directories(shadergrade_archive PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(shadergrade_archive PRIVATE sg_core PkgConfig::ARCHIVE)
target_compile_options(shadergrade_archive PRIVATE ${SHADERGRADE_WARNINGS})
set_target_properties(shadergrade_archive PROPERTIES
  PREFIX "lib" OUTPUT_NAME shadergrade_archive
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(sg_submissions PRIVATE
  SHADERGRADE_ARCHIVE_PLUGIN="$<TARGET_FILE:shadergrade_archive>")
add_dependencies(sg_submissions shadergrade_archive)

# OpenImageIO lives in a plugin that sg_image loads on first use: linked
# directly, its dependencies cost every process 0.4 s at start-up.
add_library(shadergrade_oiio MODULE src/oiio/oiio_codec.cpp)
target_link_libraries(shadergrade_oiio PRIVATE PkgConfig::OIIO)
target_compile_options(shadergrade_oiio PRIVATE ${SHADERGRADE_WARNINGS})
set_target_properties(shadergrade_oiio PROPERTIES
  PREFIX "lib" OUTPUT_NAME shadergrade_oiio
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden)

sg_module(image DEPS sg_core PkgConfig::PNG ${CMAKE_DL_LIBS} TEST_DEPS PkgConfig::OIIO)
target_compile_definitions(sg_image PRIVATE
  SHADERGRADE_OIIO_PLUGIN="$<TARGET_FILE:shadergrade_oiio>")
add_dependencies(sg_image shadergrade_oiio)
sg_module(compare DEPS sg_image Threads::Threads)
sg_module(mesh DEPS sg_core glm::glm tinyobjloader::tinyobjloader)

# The message catalogues, one TOML file per language, built into sg_lang.
file(GLOB SG_CATALOGUES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lang/*.toml)
set(SG_CATALOGUE_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/lang_catalogues.cpp)
add_custom_command(OUTPUT ${SG_CATALOGUE_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SG_CATALOGUE_SOURCE} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/lang
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_catalogues.cmake
  DEPENDS ${SG_CATALOGUES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_catalogues.cmake
  COMMENT "Embedding the message catalogues")
sg_module(lang DEPS sg_core tomlplusplus::tomlplusplus)
target_sources(sg_lang PRIVATE ${SG_CATALOGUE_SOURCE})
sg_module(glsl DEPS sg_core sg_lang glslang::glslang glslang::glslang-default-resource-limits)
# The GL libraries' headers only: the render module opens them at run time
# (see the top-level CMakeLists.txt).
sg_module(render DEPS sg_image sg_mesh sg_glsl)
target_include_directories(sg_render PRIVATE ${EGL_INCLUDE_DIRS})
target_compile_definitions(sg_render PRIVATE SHADERGRADE_EGL_SONAME="${SHADERGRADE_EGL_SONAME}")
if(SHADERGRADE_HAVE_OSMESA)
  target_include_directories(sg_render PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(sg_render PRIVATE SHADERGRADE_HAVE_OSMESA
                             SHADERGRADE_OSMESA_SONAME="${SHADERGRADE_OSMESA_SONAME}")
endif()
sg_module(texture DEPS sg_image Threads::Threads)
# OpenCV likewise, loaded by sg_stereo only when a command asks for stereo.
add_library(shadergrade_stereo MODULE src/opencv/stereo_plugin.cpp)
target_include_directories(shadergrade_stereo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(shadergrade_stereo PRIVATE shadergrade_opencv)
target_compile_options(shadergrade_stereo PRIVATE ${SHADERGRADE_WARNINGS})
set_target_properties(shadergrade_stereo PROPERTIES
  PREFIX "lib" OUTPUT_NAME shadergrade_stereo
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden)
sg_module(stereo DEPS sg_texture glm::glm ${CMAKE_DL_LIBS})
target_compile_definitions(sg_stereo PRIVATE
  SHADERGRADE_STEREO_PLUGIN="$<TARGET_FILE:shadergrade_stereo>")
add_dependencies(sg_stereo shadergrade_stereo)
sg_module(lean DEPS sg_image TEST_DEPS sg_texture)
sg_module(uvspace DEPS sg_image sg_mesh)
sg_module(normalbake DEPS sg_uvspace)
sg_module(preview DEPS sg_render sg_mesh glm::glm TEST_DEPS sg_texture)
sg_module(spec DEPS sg_compare sg_glsl glm::glm tomlplusplus::tomlplusplus)
sg_module(contract DEPS sg_spec sg_lean sg_render glm::glm)
sg_module(pipeline DEPS sg_protocol sg_lang sg_submissions sg_contract sg_spec sg_texture sg_lean sg_render sg_compare sg_mesh nlohmann_json::nlohmann_json)
sg_module(report DEPS sg_pipeline sg_lang nlohmann_json::nlohmann_json Threads::Threads)
sg_module(calibrate DEPS sg_pipeline)
sg_module(scaffold DEPS sg_core TEST_DEPS sg_spec)
sg_module(supervise DEPS sg_pipeline sg_protocol nlohmann_json::nlohmann_json Threads::Threads)
sg_module(batch DEPS sg_supervise sg_protocol sg_submissions sg_core nlohmann_json::nlohmann_json Threads::Threads)

add_library(shadergrade_lib INTERFACE)
target_link_libraries(shadergrade_lib INTERFACE sg_report sg_calibrate sg_scaffold sg_batch sg_supervise sg_pipeline sg_lean sg_uvspace sg_normalbake sg_stereo sg_preview)

# The command: src/cli/main.cpp and the options every command shares, the
# grading commands (grading/), the asset and image tools (tools/) and the
# interactive viewer (viewer/), each a thin layer over the libraries above.
file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(shadergrade ${cli_sources})
target_include_directories(shadergrade PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
# GLFW's header only: the viewer opens the library with its first window
# (viewer/glfw_library.hpp).
target_link_libraries(shadergrade PRIVATE shadergrade_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(shadergrade PRIVATE $<TARGET_PROPERTY:glfw,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(shadergrade PRIVATE SHADERGRADE_GLFW_SONAME="$<TARGET_SONAME_FILE_NAME:glfw>")
target_compile_options(shadergrade PRIVATE ${SHADERGRADE_WARNINGS})
target_compile_definitions(shadergrade PRIVATE SHADERGRADE_VERSION="${PROJECT_VERSION}")
set_target_properties(shadergrade PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
