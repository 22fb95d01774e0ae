# Orchestration: work built of several runs (studies, comparisons, the stability sweep, the
# report). No HTTP: the CLI and the service both call it.
add_library(dambreak_orchestration case_run.cpp comparison.cpp benchmark.cpp scaling_ladder.cpp
  study/study_spec.cpp study/study_plan.cpp study/study_report.cpp
  stability/stability_suite.cpp stability/stability_run.cpp stability/stability_report.cpp
  report/variant_runs.cpp report/ensemble.cpp report/report_sections.cpp report/defaults_scorecard.cpp
  report/impact_load_section.cpp report/paper_report.cpp)
target_link_libraries(dambreak_orchestration PUBLIC dambreak_api)
