herdsim_add_test(behaviors_drive_test SOURCES drive_test.cpp DEPS behaviors)
herdsim_add_test(behaviors_avoidance_test SOURCES avoidance_test.cpp DEPS behaviors)
herdsim_add_test(behaviors_wander_test SOURCES wander_test.cpp DEPS behaviors)
herdsim_add_test(behaviors_go_to_test SOURCES go_to_test.cpp DEPS behaviors)
