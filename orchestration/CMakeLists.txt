# Orchestration: work built of several runs (studies). No HTTP: the CLI and the service both call it.
add_library(dambreak_orchestration study_spec.cpp study_plan.cpp study_report.cpp scaling_ladder.cpp ensemble.cpp)
target_link_libraries(dambreak_orchestration PUBLIC dambreak_api)
