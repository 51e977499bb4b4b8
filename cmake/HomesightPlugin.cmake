include(GNUInstallDirs)
# homesight_add_plugin(NAME SOURCES a.cpp ... [LIBS ...] [NO_INSTALL])
# Builds lib<homesight_NAME>.so into HOMESIGHT_PLUGIN_OUTPUT_DIR and installs it (not with
# NO_INSTALL: the in-tree examples, which are loaded with --plugin-path only).
function(homesight_add_plugin name)
  cmake_parse_arguments(P "NO_INSTALL" "" "SOURCES;LIBS" ${ARGN})
  set(target homesight_${name})
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE homesight::sdk ${P_LIBS})
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${HOMESIGHT_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(NOT P_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/homesight/plugins)
  endif()
  set_property(GLOBAL APPEND PROPERTY HOMESIGHT_PLUGIN_TARGETS ${target})
endfunction()

# homesight_add_plugin_internals(NAME SOURCES a.cpp ... [LIBS ...])
# A plugin's building blocks as a static library homesight_NAME_internals (PIC, hidden
# visibility, so the plugin still exports only its descriptor) with src/ as its public include
# directory. The plugin links it; so do the unit tests in tests/plugins/NAME/ and benchmarks,
# instead of compiling plugin sources in. LIBS are linked PUBLIC.
# A plugin whose building blocks are headers only gets an INTERFACE library of the same name.
function(homesight_add_plugin_internals name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  set(target homesight_${name}_internals)
  if(NOT P_SOURCES)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(${target} INTERFACE homesight::sdk ${P_LIBS})
    return()
  endif()
  add_library(${target} STATIC ${P_SOURCES})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC homesight::sdk ${P_LIBS})
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()

# homesight_add_template_plugin(NAME [INTERNALS_LIBS ...] [LIBS ...] [INTERNALS_SOURCES ...]
#                               [SOURCES ...] [NO_INSTALL])
# The one plugin layout (docs/plugin-authoring.md, "The plugin template"):
#   src/algorithms/**.cpp, src/kernels/**.cpp -> homesight_NAME_internals (the call above),
#                                                linked PUBLIC with INTERNALS_LIBS
#   src/plugin.cpp, src/nodes/**.cpp          -> homesight_NAME (the plugin), linking the
#                                                internals and LIBS
# INTERNALS_SOURCES and SOURCES add files that live outside those folders.
function(homesight_add_template_plugin name)
  cmake_parse_arguments(P "NO_INSTALL" "" "INTERNALS_LIBS;LIBS;INTERNALS_SOURCES;SOURCES" ${ARGN})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/src)
  file(GLOB_RECURSE internal_sources CONFIGURE_DEPENDS ${src}/algorithms/*.cpp ${src}/kernels/*.cpp)
  homesight_add_plugin_internals(${name} SOURCES ${internal_sources} ${P_INTERNALS_SOURCES} LIBS ${P_INTERNALS_LIBS})
  file(GLOB_RECURSE node_sources CONFIGURE_DEPENDS ${src}/nodes/*.cpp)
  set(install_flag)
  if(P_NO_INSTALL)
    set(install_flag NO_INSTALL)
  endif()
  homesight_add_plugin(${name} SOURCES ${src}/plugin.cpp ${node_sources} ${P_SOURCES}
    LIBS homesight_${name}_internals ${P_LIBS} ${install_flag})
endfunction()
