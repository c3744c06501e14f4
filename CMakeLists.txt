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

# Every dependency is a Debian 12 package (scripts/setup.sh installs them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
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

if(SHADERGRADE_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(harness)

if(SHADERGRADE_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

if(SHADERGRADE_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
