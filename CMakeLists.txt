cmake_minimum_required(VERSION 3.25)
project(shadergrade VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHADERGRADE_WERROR "Treat warnings as errors" OFF)
# A student kit (`shadergrade kit`) has no tests/ and no bench/ folder: their
# tests and benchmarks need the reference solutions. There both default to off.
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  set(shadergrade_full_repository ON)
else()
  set(shadergrade_full_repository OFF)
endif()
option(SHADERGRADE_BUILD_TESTS "Build the tests" ${shadergrade_full_repository})
option(SHADERGRADE_BUILD_BENCHMARKS "Build the benchmark programs" ${shadergrade_full_repository})
# Sanitizer builds (clang; `make sanitize` and `make fuzz`). Only the
# project's own code is instrumented: the Debian libraries are not, which
# AddressSanitizer and UndefinedBehaviorSanitizer tolerate.
option(SHADERGRADE_SANITIZE "Instrument with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADERGRADE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies SHADERGRADE_SANITIZE)"
       OFF)
if(SHADERGRADE_FUZZ)
  set(SHADERGRADE_SANITIZE ON CACHE BOOL "" FORCE)
endif()
if(SHADERGRADE_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHADERGRADE_SANITIZE and SHADERGRADE_FUZZ need clang (CXX=clang++)")
  endif()
  # UB stops the program, so a test or a fuzzer fails on it instead of
  # printing a line nobody reads. The vptr check is off: it needs the RTTI of
  # every polymorphic class whose members are called, and Debian builds
  # glslang without RTTI (libglslang.a has no typeinfo for its AST classes).
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
                 -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_compile_options(${sanitizers})
  add_link_options(-fsanitize=address,undefined)
  if(SHADERGRADE_FUZZ)
    # Coverage for the fuzzers in every library they reach; the unit tests of
    # the same build run with it too (the ASan runtime has the hooks).
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

# Every dependency is a Debian 12 package (scripts/setup.sh installs them).
find_package(PkgConfig REQUIRED)
# Two ways to a headless GL context: EGL always, OSMesa where it exists (Mesa
# removed it in 25.1; without it the build renders with EGL only).
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
option(SHADERGRADE_OSMESA "Build the OSMesa backend where libOSMesa is found" ON)
if(OSMESA_FOUND AND SHADERGRADE_OSMESA)
  set(SHADERGRADE_HAVE_OSMESA ON)
else()
  set(SHADERGRADE_HAVE_OSMESA OFF)
  message(STATUS "OSMesa not used: shadergrade renders with EGL only")
endif()
# Neither is linked: the renderer opens them when it makes its first context
# (harness/include/shadergrade/shared_library.hpp), so that a command that does not
# render loads no GL and no LLVM. It opens them by soname, read here from
# the library pkg-config would link.
function(shadergrade_soname prefix out)
  list(GET ${prefix}_LINK_LIBRARIES 0 library)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${library} OUTPUT_VARIABLE dump ERROR_QUIET)
  string(REGEX MATCH "SONAME +([^ \n]+)" found "${dump}")
  if(found)
    set(soname ${CMAKE_MATCH_1})
  else()
    # libEGL.so -> libEGL.so.1.1.0 -> libEGL.so.1, the usual soname.
    get_filename_component(real ${library} REALPATH)
    get_filename_component(soname ${real} NAME)
    string(REGEX REPLACE "(\\.so\\.[0-9]+).*$" "\\1" soname "${soname}")
  endif()
  message(STATUS "${prefix} is opened at run time as ${soname}")
  set(${out} ${soname} PARENT_SCOPE)
endfunction()
shadergrade_soname(EGL SHADERGRADE_EGL_SONAME)
if(SHADERGRADE_HAVE_OSMESA)
  shadergrade_soname(OSMESA SHADERGRADE_OSMESA_SONAME)
endif()
# OpenImageIO's CMake config in Debian 12 names OpenCV's include folder, so
# find_package(OpenImageIO) fails without OpenCV; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(ARCHIVE REQUIRED IMPORTED_TARGET libarchive)
find_package(glslang CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)  # the window of `shadergrade view`
find_package(Threads REQUIRED)
# OpenCV's modules for `normalmap --stereo`, in a plugin of their own. Debian
# ships OpenCV's CMake config and opencv4.pc only in libopencv-dev, which
# pulls in every module (Qt, VTK, FFmpeg...), so the four -dev packages the
# plugin needs are found one by one.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(shadergrade_opencv INTERFACE)
target_include_directories(shadergrade_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
foreach(module calib3d features2d imgproc core)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  target_link_libraries(shadergrade_opencv INTERFACE ${OPENCV_${module}_LIBRARY})
endforeach()

if(SHADERGRADE_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(harness)

if(SHADERGRADE_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
# The fuzz targets: libFuzzer programs with SHADERGRADE_FUZZ, and in every
# test build replay programs that run their corpus and regression inputs.
if((SHADERGRADE_FUZZ OR SHADERGRADE_BUILD_TESTS) AND
   EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()

if(SHADERGRADE_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()

# `make package`: a .deb for the Debian release it is built on, with the
# command, its image plugin, a man page and the public sheets as a student
# kit holds them (baked reference and mistake images, hints, templates; no
# solution shaders, no grading files). dpkg-shlibdeps finds the libraries
# the binaries link; what Mesa loads at run time is named here.
install(TARGETS shadergrade RUNTIME DESTINATION bin)
install(TARGETS shadergrade_oiio shadergrade_stereo shadergrade_archive
        LIBRARY DESTINATION lib/shadergrade)
install(FILES harness/man/shadergrade.1 DESTINATION share/man/man1)
set(shadergrade_package_data ${CMAKE_BINARY_DIR}/package-data)
file(GLOB shadergrade_public_sheets LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/exercises
     ${PROJECT_SOURCE_DIR}/exercises/*)
set(shadergrade_kit_commands)
foreach(sheet ${shadergrade_public_sheets})
  if(EXISTS ${PROJECT_SOURCE_DIR}/exercises/${sheet}/sheet.toml)
    list(APPEND shadergrade_kit_commands
         COMMAND shadergrade kit --sheet exercises/${sheet} --out ${shadergrade_package_data}/${sheet})
    foreach(part exercises reference student)
      install(DIRECTORY ${shadergrade_package_data}/${sheet}/${part} DESTINATION share/shadergrade
              OPTIONAL)
    endforeach()
  endif()
endforeach()
add_custom_target(shadergrade-package-data
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${shadergrade_package_data}
  ${shadergrade_kit_commands}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS shadergrade
  COMMENT "The public sheets for the package, as student kits hold them")

# The release goes into the version ("0.1.0+deb12"), so that packages built
# on different releases are told apart.
set(shadergrade_release "")
if(EXISTS /etc/os-release)
  file(STRINGS /etc/os-release os_version_id REGEX "^VERSION_ID=")
  string(REGEX REPLACE "^VERSION_ID=\"?([^\"]*)\"?$" "\\1" shadergrade_release "${os_version_id}")
endif()
if(shadergrade_release STREQUAL "")
  set(shadergrade_release testing)
endif()
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME shadergrade)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION}+deb${shadergrade_release})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "grades GLSL shader exercises against reference renders")
set(CPACK_PACKAGE_DESCRIPTION
    "shadergrade validates students' GLSL shaders with glslang, renders fixed scenes headlessly with Mesa (OSMesa or EGL), compares them with reference renders within FLIP tolerances, and reports grades, hints and diff images. Includes the public exercise sheets.")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "shadergrade maintainers <shadergrade@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded by libEGL and OSMesa at run time, so no linked library names them.
# So are libEGL and libOSMesa (opened by the renderer) and GLFW (by the viewer).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl1, libegl-mesa0, libgl1-mesa-dri, libglfw3 | libglfw3-wayland")
if(SHADERGRADE_HAVE_OSMESA)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libosmesa6")
endif()
set(CPACK_STRIP_FILES ON)
include(CPack)
