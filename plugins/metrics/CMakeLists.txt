find_package(OpenCV REQUIRED COMPONENTS core imgproc)
# The bin-wise kernel (src/kernels, headers only) is the interface library
# homesight_metrics_internals; the metrics (src/nodes, one component per file) make the plugin.
homesight_add_template_plugin(metrics LIBS ${OpenCV_LIBS})
target_include_directories(homesight_metrics SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
