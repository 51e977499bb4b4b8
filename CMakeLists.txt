cmake_minimum_required(VERSION 3.18)
# C is enabled only because Debian's VTK config (pulled in by PCL) looks for MPI_C.
project(homesight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOMESIGHT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(HOMESIGHT_FRAMEWORK_ONLY "Build only the framework and its tests (fast sanitizer builds)" OFF)
option(HOMESIGHT_BUILD_TESTS "Build the tests" ON)
option(HOMESIGHT_BUILD_BENCH "Build the benchmarks" ON)
option(HOMESIGHT_TSAN "Build with ThreadSanitizer" OFF)
option(HOMESIGHT_FUZZ "Build the libFuzzer targets in fuzz/ (clang; ASan + UBSan)" OFF)

add_compile_options(-Wall -Wextra)
include(cmake/Sanitizers.cmake)

# Everything we build lands in predictable places: bin/ for programs, lib/ for the framework,
# lib/homesight/plugins for plugins (the loader's first search directory).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(HOMESIGHT_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/homesight/plugins)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

include(GNUInstallDirs)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost REQUIRED COMPONENTS filesystem)
find_package(Threads REQUIRED)
find_package(doctest REQUIRED)
# PCL's config prints a lot and looks for optional things; only the components we use.
# Debian's VTK (pulled in by pcl_io) names MPI::MPI_C in its link interface.
find_package(MPI QUIET COMPONENTS C)
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters features search kdtree sample_consensus segmentation)

# Compiler quirks in third-party headers are not ours to fix: mark them SYSTEM.
include_directories(SYSTEM ${PCL_INCLUDE_DIRS})

include(cmake/HomesightPlugin.cmake)

add_subdirectory(framework)
homesight_quiet_system_header_warnings()
if(NOT HOMESIGHT_FRAMEWORK_ONLY)
  file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/plugins/*)
  foreach(dir ${plugin_dirs})
    if(EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
  # The plugin-authoring examples (docs/plugin-authoring.md), run by tests/examples/.
  add_subdirectory(examples/authoring)
endif()
if(HOMESIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HOMESIGHT_FUZZ)
  add_subdirectory(fuzz)
endif()
if(HOMESIGHT_BUILD_BENCH AND NOT HOMESIGHT_FRAMEWORK_ONLY AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
