add_library(dambreak_api case_json.cpp result_json.cpp presets.cpp stability_suite.cpp comparison.cpp study.cpp)
target_link_libraries(dambreak_api PUBLIC dambreak_engine nlohmann_json::nlohmann_json)
