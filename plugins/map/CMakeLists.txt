# The map plugin: the semantic map picture (figure 1-2), the floor-aligned map frame and the walls.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# The map layout, drawing, walls and floor frame (src/algorithms) form the static library
# homesight_map_internals, which the unit tests link; it links the multi-view maps it draws
# (homesight_multiview_internals). The nodes (src/nodes) and src/plugin.cpp make the plugin.
homesight_add_template_plugin(map INTERNALS_LIBS homesight_multiview_internals ${OpenCV_LIBS})
target_include_directories(homesight_map_internals SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
