# flockid: the flock-identification core. Standard library and base only.
herdsim_add_library(flockid
  SOURCES
    src/grid_labeller.cpp
    src/compact_area.cpp
    src/enclosing_circle.cpp
    src/exact_labeller.cpp
    src/flock_blobs.cpp
    src/grid_points_labeller.cpp
    src/methods.cpp
    src/metrics.cpp
    src/perceived_centre.cpp
    src/point_labeller.cpp
    src/scene_generator.cpp
    src/grid_run_scan.cpp
    src/grid_two_pass.cpp
    src/timed_label.cpp
    src/truth.cpp
  DEPS base
)
