find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
# The surface sampling and surflets (src/algorithms) and the surflet-pair kernel (src/kernels)
# form the static library homesight_features_internals, which the plugin and the unit tests link;
# the features (src/nodes, one per file) and src/plugin.cpp make the plugin.
homesight_add_template_plugin(features INTERNALS_LIBS ${PCL_LIBRARIES} LIBS ${OpenCV_LIBS})
target_include_directories(homesight_features SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# No feature reads errno or enables floating-point traps: square roots and divisions then
# vectorise (SPRH relates its pairs in batches, kernels/surflet_pairs.cpp). Neither flag changes
# a computed value.
target_compile_options(homesight_features_internals PRIVATE -fno-math-errno -fno-trapping-math)
target_compile_options(homesight_features PRIVATE -fno-math-errno -fno-trapping-math)
