find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# The plugin template (docs/plugin-authoring.md): the file formats (src/algorithms/formats) and
# the simulator's renderer, scenes, object library and dataset format (src/algorithms/simulator)
# form homesight_io_internals, which unit tests, fuzz targets and benchmarks link; the nodes
# (src/nodes, the simulator's among them) and src/plugin.cpp make the plugin.
homesight_add_template_plugin(io INTERNALS_LIBS ${PCL_LIBRARIES} ${OpenCV_LIBS})
target_include_directories(homesight_io_internals SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# The renderer's per-pixel floor, round and square root become inline instructions instead of
# libm calls (GCC expands them without SSE4.1 only when FP traps are off; errno is never read).
# Neither flag changes a computed value: the simulated frames stay byte-identical.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/algorithms/simulator/kinect.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
