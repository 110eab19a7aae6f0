# flockid: the flock-identification core. Standard library only.
herdsim_add_library(flockid
  SOURCES
    src/grid_labeller.cpp
)
