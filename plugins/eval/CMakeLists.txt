find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# The measures and pictures (src/algorithms) form the static library homesight_eval_internals, so
# the unit tests in tests/plugins/eval/ link them directly; the nodes (src/nodes) and
# src/plugin.cpp make the plugin.
homesight_add_template_plugin(eval INTERNALS_LIBS ${PCL_LIBRARIES} ${OpenCV_LIBS})
target_include_directories(homesight_eval_internals SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
