# CLI tests: they run the real herdsim binary (HERDSIM_BIN), so it must be built first.
find_package(PNG REQUIRED)
herdsim_add_test(test_label_cli SOURCES label_cli_test.cpp DEPS flockid PNG::PNG)
add_dependencies(test_label_cli herdsim)
