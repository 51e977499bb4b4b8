find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# The building blocks (file formats: PCD, images, poses, RGB-D layouts in src/algorithms/formats;
# the simulator's renderer, scenes and object library; the dataset format) form the static library
# homesight_io_internals, so unit tests, fuzz targets and benchmarks link them instead of compiling
# plugin sources in. The nodes (src/nodes, and the simulator's node files) and src/plugin.cpp make
# the plugin. The simulator keeps its own folder (src/simulator), building blocks and nodes side by
# side: its building blocks are listed here, the rest of its files are node files.
set(io_simulator_internal_sources
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/bvh.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/cloud_pool.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/geometry.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/kinect.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/object_library.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/presets.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/room.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/scene.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/dataset_format.cpp)
file(GLOB io_simulator_node_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/*.cpp)
list(REMOVE_ITEM io_simulator_node_sources ${io_simulator_internal_sources})
homesight_add_template_plugin(io INTERNALS_LIBS ${PCL_LIBRARIES} ${OpenCV_LIBS}
  INTERNALS_SOURCES ${io_simulator_internal_sources} SOURCES ${io_simulator_node_sources})
target_include_directories(homesight_io_internals SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# simulator/dataset_format.cpp includes "formats/..." (the formats' folder before it moved into
# src/algorithms); everything else includes "algorithms/formats/...".
target_include_directories(homesight_io_internals PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/algorithms)
# The renderer's per-pixel floor, round and square root become inline instructions instead of
# libm calls (GCC expands them without SSE4.1 only when FP traps are off; errno is never read).
# Neither flag changes a computed value: the simulated frames stay byte-identical.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/kinect.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
