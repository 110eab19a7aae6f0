# behaviors: sheep and shepherd controllers on plain observation structs (no Box2D).
add_library(behaviors INTERFACE)
add_library(herdsim::behaviors ALIAS behaviors)
target_include_directories(behaviors INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(behaviors INTERFACE flockid)
