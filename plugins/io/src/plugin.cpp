// The io plugin: dataset readers and writers, and the simulated Kinect home.
#include "homesight/plugin.h"

// One line per file of src/nodes/ (each defines homesight::io::register_<part>), and the
// simulator's nodes, which live in simulator/.
#define IO_PARTS(X)                             \
  X(pcd_reader)        /* io.pcd */             \
  X(rgbd_reader)       /* io.rgbd */            \
  X(washington_reader) /* io.washington_rgbd */ \
  X(pcd_writer)        /* io.pcd_writer */      \
  X(image_writer)      /* io.image_writer */    \
  X(snapshot_writer)   /* io.snapshot */        \
  X(simulator)         // simulator/: io.simulator, io.dataset, io.dataset_writer
HOMESIGHT_PLUGIN_PARTS(homesight::io, register_io, IO_PARTS)

HOMESIGHT_PLUGIN("io", "0.1.0", register_io)
