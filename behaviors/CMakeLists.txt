# behaviors: sheep and shepherd controllers on plain observation structs (no Box2D).
herdsim_add_library(behaviors
  SOURCES
    src/avoidance.cpp
    src/builtin_behaviors.cpp
    src/drive.cpp
    src/flock_identifier.cpp
    src/flock_tracker.cpp
    src/formation.cpp
    src/go_to.cpp
    src/occupancy_grid.cpp
    src/path_planner.cpp
    src/registry.cpp
    src/strombom_sheep.cpp
    src/shepherd_team.cpp
    src/strombom_shepherd.cpp
    src/wander.cpp
  DEPS flockid base
)
