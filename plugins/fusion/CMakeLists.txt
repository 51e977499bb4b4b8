# The fusion plugin: multi-modal fusion of per-feature scores (thesis §6.3.3, §7.5).
# The score algebra and the fusion tree (src/algorithms) form the static library
# homesight_fusion_internals, which the unit tests link, and so do the multiview and map plugins
# (plugins/multiview, plugins/map) for the score algebra; the nodes (src/nodes) and
# src/plugin.cpp make the plugin.
homesight_add_template_plugin(fusion)
