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
function(homesight_add_plugin_internals name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  set(target homesight_${name}_internals)
  add_library(${target} STATIC ${P_SOURCES})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC homesight::sdk ${P_LIBS})
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()
