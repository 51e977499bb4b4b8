# The plugin-authoring ladder (docs/plugin-authoring.md): four steps in one plugin, `ladder`.
# In the homesight build it is one more plugin target, built into lib/homesight/example-plugins
# (out of the default search path: load it with --plugin-path); tests/examples/ runs its
# pipelines. On its own it builds against an installed SDK, like examples/third_party_plugin:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<homesight prefix> && ninja -C build
#   homesight --plugin-path build/plugins inspect ladder.hue_histogram
cmake_minimum_required(VERSION 3.18)
# The plugin template (docs/plugin-authoring.md): src/plugin.cpp and src/nodes/ make the plugin,
# src/algorithms/ (here only the Extents type, a header) the library homesight_ladder_internals.
if(TARGET homesight::sdk)
  set(HOMESIGHT_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/homesight/example-plugins)
  homesight_add_template_plugin(ladder NO_INSTALL)
else()
  # C only because Debian's VTK config (pulled in by PCL) looks for MPI_C.
  project(homesight_plugin_ladder LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(homesight REQUIRED)  # homesight::sdk, homesight_add_plugin() and homesight_add_template_plugin()
  # homesight/types/frame.h holds a pcl::PointCloud: a plugin that reads frames needs PCL's
  # headers (the SDK target does not carry them).
  find_package(MPI QUIET COMPONENTS C)
  find_package(PCL 1.13 REQUIRED COMPONENTS common)
  include_directories(SYSTEM ${PCL_INCLUDE_DIRS})
  set(HOMESIGHT_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
  homesight_add_template_plugin(ladder)
endif()
