herdsim_add_test(test_atomic_file SOURCES atomic_file_test.cpp DEPS sim)
