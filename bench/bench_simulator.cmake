# The simulator bench renders with the io plugin's renderer (its internals library).
target_link_libraries(${target} PRIVATE homesight_io_internals)
