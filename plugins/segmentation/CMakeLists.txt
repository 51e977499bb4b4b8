# The stages and kernels (src/algorithms, src/kernels) are a static library the plugin's nodes
# and the unit tests link; the nodes (src/nodes) make the plugin.
file(GLOB_RECURSE segmentation_internal_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/algorithms/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/kernels/*.cpp)
homesight_add_plugin_internals(segmentation SOURCES ${segmentation_internal_sources} LIBS ${PCL_LIBRARIES})
file(GLOB_RECURSE segmentation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/nodes/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plugin.cpp)
homesight_add_plugin(segmentation SOURCES ${segmentation_sources} LIBS homesight_segmentation_internals ${PCL_LIBRARIES})
target_include_directories(homesight_segmentation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# No stage reads errno or enables floating-point traps: a square root is then one instruction,
# not a branch to the libm call that would set errno (the floor band's normals take one per
# pixel), and masked pixel loops vectorise. Neither flag changes a computed value.
target_compile_options(homesight_segmentation_internals PRIVATE -fno-math-errno -fno-trapping-math)
target_compile_options(homesight_segmentation PRIVATE -fno-math-errno -fno-trapping-math)
