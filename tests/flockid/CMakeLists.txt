herdsim_add_test(test_grid_labeller SOURCES grid_labeller_test.cpp DEPS flockid behaviors)
herdsim_add_test(test_point_labelling INTERNAL
  SOURCES exact_labeller_test.cpp grid_points_labeller_test.cpp enclosing_circle_test.cpp
          point_labeller_test.cpp methods_test.cpp
  DEPS flockid)
herdsim_add_test(test_flock_baselines INTERNAL
  SOURCES compact_area_test.cpp flock_blobs_test.cpp perceived_centre_test.cpp DEPS flockid)
herdsim_add_test(test_flock_metrics SOURCES metrics_test.cpp truth_test.cpp DEPS flockid)
herdsim_add_test(test_scene_generator SOURCES scene_generator_test.cpp DEPS flockid)
