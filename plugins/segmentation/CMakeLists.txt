# The stages and kernels (src/algorithms, src/kernels) are a static library the plugin's nodes
# and the unit tests link; the nodes (src/nodes) make the plugin (the plugin template).
homesight_add_template_plugin(segmentation INTERNALS_LIBS ${PCL_LIBRARIES} LIBS ${PCL_LIBRARIES})
# No stage reads errno or enables floating-point traps: a square root is then one instruction,
# not a branch to the libm call that would set errno (the floor band's normals take one per
# pixel), and masked pixel loops vectorise. Neither flag changes a computed value.
target_compile_options(homesight_segmentation_internals PRIVATE -fno-math-errno -fno-trapping-math)
target_compile_options(homesight_segmentation PRIVATE -fno-math-errno -fno-trapping-math)
