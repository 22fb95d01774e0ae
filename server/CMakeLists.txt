add_executable(dambreak main.cpp cli/case_source.cpp cli/run_command.cpp cli/bench_command.cpp cli/serve_command.cpp)
target_link_libraries(dambreak PRIVATE dambreak_api)
set_target_properties(dambreak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
