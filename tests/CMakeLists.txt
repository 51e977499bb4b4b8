# One doctest executable per test file; ctest runs each. Test-only plugins (trivial nodes, a
# plugin with the wrong ABI, a duplicate) go to their own directory so the real plugin dir
# stays clean.
set(HOMESIGHT_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/homesight/test-plugins)

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(homesight_test_support STATIC ${support_sources})
target_include_directories(homesight_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(homesight_test_support PUBLIC homesight::sdk doctest::doctest)
# PRIVATE: absolute paths on every test's command line would defeat ccache across checkouts.
target_compile_definitions(homesight_test_support PRIVATE
  HOMESIGHT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HOMESIGHT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  HOMESIGHT_PLUGIN_DIR="${HOMESIGHT_PLUGIN_OUTPUT_DIR}"
  HOMESIGHT_TEST_PLUGIN_DIR="${HOMESIGHT_TEST_PLUGIN_DIR}"
  HOMESIGHT_CLI="$<TARGET_FILE:homesight>")

# Test plugins: fixtures/plugins/<name>.cpp → libhomesight_test_<name>.so
file(GLOB fixture_plugins CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/plugins/*.cpp)
set(test_plugin_targets)
foreach(src ${fixture_plugins})
  get_filename_component(stem ${src} NAME_WE)
  add_library(homesight_test_${stem} MODULE ${src})
  target_link_libraries(homesight_test_${stem} PRIVATE homesight::sdk)
  # Plugins that must be refused or clash live in bad/, so the good one can be loaded by directory.
  set(out_dir ${HOMESIGHT_TEST_PLUGIN_DIR}/bad)
  if(stem STREQUAL "testnodes")
    set(out_dir ${HOMESIGHT_TEST_PLUGIN_DIR})
  elseif(stem STREQUAL "crash_on_load")
    set(out_dir ${HOMESIGHT_TEST_PLUGIN_DIR}/crash)  # loading it ends the process
  elseif(stem STREQUAL "hang_on_load")
    set(out_dir ${HOMESIGHT_TEST_PLUGIN_DIR}/hang)  # loading it never returns
  endif()
  set_target_properties(homesight_test_${stem} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${out_dir})
  list(APPEND test_plugin_targets homesight_test_${stem})
endforeach()
if(TARGET homesight_test_wrong_abi)
  target_compile_definitions(homesight_test_wrong_abi PRIVATE HOMESIGHT_PLUGIN_ABI=999u)
endif()

get_property(all_plugin_targets GLOBAL PROPERTY HOMESIGHT_PLUGIN_TARGETS)
set(test_dirs framework)
if(NOT HOMESIGHT_FRAMEWORK_ONLY)
  file(GLOB plugin_test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/plugins/* ${CMAKE_CURRENT_SOURCE_DIR}/pipelines ${CMAKE_CURRENT_SOURCE_DIR}/sdk ${CMAKE_CURRENT_SOURCE_DIR}/examples)
  list(APPEND test_dirs ${plugin_test_dirs})
endif()

foreach(dir ${test_dirs})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp)
  foreach(src ${test_sources})
    get_filename_component(stem ${src} NAME_WE)
    string(REPLACE "/" "_" prefix ${dir})
    set(target ${prefix}_${stem})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE homesight_test_support ${PCL_LIBRARIES})
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    add_dependencies(${target} homesight ${test_plugin_targets})
    if(NOT dir STREQUAL "framework")
      add_dependencies(${target} ${all_plugin_targets})  # plugin and pipeline tests load the real plugins
    endif()
    # A plugin may build its internals as a static library homesight_<plugindir>_internals
    # (with a PUBLIC include dir); the tests in tests/plugins/<plugindir>/ link it.
    string(REGEX REPLACE "^plugins/" "" plugin_dir ${dir})
    if(NOT plugin_dir STREQUAL dir AND TARGET homesight_${plugin_dir}_internals)
      target_link_libraries(${target} PRIVATE homesight_${plugin_dir}_internals)
    endif()
    add_test(NAME ${target} COMMAND ${target} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(${target} PROPERTIES TIMEOUT 600)
  endforeach()
endforeach()

# `homesight report`'s HTML/SVG building is a static library (framework/src/report/) its unit test links.
if(TARGET framework_test_report)
  target_link_libraries(framework_test_report PRIVATE homesight_report)
endif()

# The SDK test builds examples/third_party_plugin against the SDK this build installs, with the
# same compiler: an instrumented SDK needs the plugin and its test built with the same sanitizers.
if(TARGET sdk_test_third_party_plugin)
  set(nested_flags "")
  if(HOMESIGHT_SANITIZE)
    set(nested_flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
  endif()
  target_compile_definitions(sdk_test_third_party_plugin PRIVATE
    HOMESIGHT_NESTED_CXX_COMPILER="${CMAKE_CXX_COMPILER}" HOMESIGHT_NESTED_CXX_FLAGS="${nested_flags}")
endif()
