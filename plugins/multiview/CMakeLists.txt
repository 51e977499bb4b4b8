# The multiview plugin: multi-view fusion by position and by sector (thesis §5.5, §6.3.4).
# The multi-view maps and the ground truth of a view (src/algorithms) form the static library
# homesight_multiview_internals; it links the fusion plugin's score algebra
# (homesight_fusion_internals). The map plugin links it for the map objects.
homesight_add_template_plugin(multiview INTERNALS_LIBS homesight_fusion_internals)
# OpenCV for the tests that read the semantic map's pictures back (as the fusion internals gave
# them before the split).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(homesight_multiview_internals PUBLIC ${OpenCV_LIBS})
target_include_directories(homesight_multiview_internals SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
