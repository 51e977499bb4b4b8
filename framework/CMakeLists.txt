file(GLOB_RECURSE framework_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER framework_sources EXCLUDE REGEX "/src/(cli|report)/")

add_library(homesight_framework SHARED ${framework_sources})
add_library(homesight::sdk ALIAS homesight_framework)
target_include_directories(homesight_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(homesight_framework PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(homesight_framework
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yaml-cpp Boost::filesystem ${CMAKE_DL_LIBS} ${PCL_COMMON_LIBRARIES})
set_target_properties(homesight_framework PROPERTIES
  OUTPUT_NAME homesight
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME sdk
  INSTALL_RPATH "$ORIGIN")

# `homesight report` (src/report/): HTML and SVG building, a static library so tests can link it.
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/report/*.cpp)
add_library(homesight_report STATIC ${report_sources})
target_include_directories(homesight_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(homesight_report PUBLIC homesight_framework PRIVATE yaml-cpp)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(homesight ${cli_sources})
target_include_directories(homesight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(homesight PRIVATE homesight_framework homesight_report yaml-cpp)
set_target_properties(homesight PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# --- SDK install: headers, library, CMake package (find_package(homesight) → homesight::sdk)
install(TARGETS homesight_framework EXPORT homesightTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS homesight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/homesight DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_SOURCE_DIR}/cmake/HomesightPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/homesight)
install(EXPORT homesightTargets NAMESPACE homesight:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/homesight)
include(CMakePackageConfigHelpers)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/homesightConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/homesightConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/homesight)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/homesightConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/homesightConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/homesightConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/homesight)
