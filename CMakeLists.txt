cmake_minimum_required(VERSION 3.25)
project(susano VERSION 0.1.0 DESCRIPTION "RoboCup SSL simulator and team AI" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Rebuilds of the same sources (branches, worktrees) come from ccache when it is installed.
find_program(SUSANO_CCACHE ccache)
if(SUSANO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SUSANO_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${SUSANO_CCACHE})
endif()

option(SUSANO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUSANO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SUSANO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Dependencies: Debian packages only (scripts/install-deps installs them).
find_package(Protobuf REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Warnings for project code only (generated protobuf code gets none of these).
add_library(susano_warnings INTERFACE)
target_compile_options(susano_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(SUSANO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the repository's data lives (fonts, golden images, scenario files) for tests.
set(SUSANO_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(ai)
add_subdirectory(scenarios)
add_subdirectory(renderings)
add_subdirectory(cli)

if(SUSANO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
