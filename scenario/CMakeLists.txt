# scenario: the scenario types, their schema, the loader (one file per job: YAML reading,
# overrides, maps, schema, dump) and the one home of validation. Above behaviors, below sim;
# only scenario/src sees yaml-cpp.
find_package(yaml-cpp REQUIRED)
herdsim_add_library(scenario
  SOURCES
    src/choices.cpp
    src/diagnostics.cpp
    src/dump.cpp
    src/loader.cpp
    src/maps.cpp
    src/overrides.cpp
    src/placement_checks.cpp
    src/schema.cpp
    src/validate.cpp
    src/yaml_reader.cpp
  DEPS behaviors flockid base
  PRIVATE_DEPS yaml-cpp
)
