# The MLP bench trains on classifiers.mlp's building blocks directly (the kernels the node calls).
target_link_libraries(${target} PRIVATE homesight_classifiers_internals)
