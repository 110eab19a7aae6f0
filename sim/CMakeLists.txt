# sim: the Box2D world, sensors, scenario loading and the run loop. Only sim/src sees Box2D.
find_package(box2d CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
herdsim_add_library(sim
  SOURCES
    src/atomic_file.cpp
    src/scenario_loader.cpp
    src/arena.cpp
    src/behaviour_dispatch.cpp
    src/bitmap_boxes.cpp
    src/box2d_timer.cpp
    src/identify_flocks.cpp
    src/placement.cpp
    src/sensors.cpp
    src/spatial_hash.cpp
    src/static_geometry.cpp
    src/world.cpp
    src/image_io.cpp
    src/npy.cpp
    src/stop_signals.cpp
  DEPS behaviors flockid
  PRIVATE_DEPS box2d::box2d yaml-cpp PNG::PNG
)

# Sweeps (`herdsim sweep`): grid expansion, child-process runs, tables; MPI optional.
find_package(nlohmann_json REQUIRED)
target_sources(sim PRIVATE
  src/sweep.cpp src/sweep_mpi.cpp src/sweep_processes.cpp src/sweep_results.cpp
  src/sweep_runner.cpp src/sweep_spec.cpp)
target_link_libraries(sim PRIVATE nlohmann_json::nlohmann_json)
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(sim PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sim PRIVATE HERDSIM_HAVE_MPI)
  message(STATUS "herdsim: MPI found (herdsim sweep --mpi enabled)")
else()
  message(STATUS "herdsim: MPI not found (herdsim sweep --mpi disabled)")
endif()

# Headless runs (`herdsim run`): the run loop, its outputs (metrics, summary, trajectory), progress.
find_package(nlohmann_json REQUIRED)
target_sources(sim PRIVATE src/runner.cpp src/trajectory.cpp src/progress.cpp)
target_link_libraries(sim PRIVATE nlohmann_json::nlohmann_json)
