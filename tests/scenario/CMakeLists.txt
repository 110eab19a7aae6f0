# The scenario library: loading, overrides, schema, dump and validation.
herdsim_add_test(test_scenario_loader SOURCES loader_test.cpp DEPS sim)
