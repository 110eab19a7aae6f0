herdsim_add_test(test_atomic_file SOURCES atomic_file_test.cpp DEPS sim)
find_package(PNG REQUIRED)
herdsim_add_test(test_image_io SOURCES image_io_test.cpp DEPS sim PNG::PNG)
