# The classifiers plugin: the feed-forward network (thesis §5.4) and the nearest-neighbour
# classifier with physically guided model selection (§6.2–6.3, §7.6.2).
# FLANN is used header-only (its kd-tree templates); its serialisation code wants lz4.
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)

# The building blocks (network, training, model selection, search, model store: src/algorithms)
# form the static library homesight_classifiers_internals, so unit tests and benchmarks link them
# instead of compiling plugin sources in; the nodes (src/nodes) and src/plugin.cpp make the plugin.
homesight_add_template_plugin(classifiers INTERNALS_LIBS Threads::Threads)
target_include_directories(homesight_classifiers_internals SYSTEM PRIVATE ${FLANN_INCLUDE_DIR})
target_link_libraries(homesight_classifiers_internals PRIVATE ${LZ4_LIBRARY})
