find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# The building blocks (file formats: PCD, images, poses, RGB-D layouts; the simulator's renderer,
# scenes and object library; the dataset format) form a static library, so unit tests, fuzz
# targets and benchmarks link them instead of compiling plugin sources in. The nodes and the
# plugin descriptor stay in the plugin.
file(GLOB io_internal_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/formats/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/bvh.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/cloud_pool.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/geometry.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/kinect.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/object_library.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/presets.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/room.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/scene.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/dataset_format.cpp)
homesight_add_plugin_internals(io SOURCES ${io_internal_sources} LIBS ${PCL_LIBRARIES} ${OpenCV_LIBS})
target_include_directories(homesight_io_internals SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# The renderer's per-pixel floor, round and square root become inline instructions instead of
# libm calls (GCC expands them without SSE4.1 only when FP traps are off; errno is never read).
# Neither flag changes a computed value: the simulated frames stay byte-identical.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/simulator/kinect.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")

file(GLOB_RECURSE io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM io_sources ${io_internal_sources})
homesight_add_plugin(io SOURCES ${io_sources} LIBS homesight_io_internals)
