add_library(dambreak_service
  service/job.cpp
  service/accepted_case.cpp
  service/job_store.cpp
  service/local_job_manager.cpp
  service/job_runner.cpp
  service/study_manager.cpp
  service/study_store.cpp
  service/calibration_thread.cpp
  service/http_api.cpp
  service/http_api_jobs.cpp
  service/http_api_results.cpp
  service/http_api_pictures.cpp
  service/http_api_studies.cpp
  service/http_request.cpp
  service/metrics.cpp
  service/http_server.cpp
  service/connection.cpp
  service/connection_room.cpp
  service/request_arrival.cpp
  service/client_pacer.cpp
  service/elastic_thread_pool.cpp
  service/logger.cpp
  service/job_events.cpp
  service/retention.cpp
  service/stored_results.cpp
  service/bearer_tokens.cpp
  service/result_bodies.cpp)
# /metrics names the build it serves (dambreak_build_info).
target_compile_definitions(dambreak_service PRIVATE DAMBREAK_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(dambreak_service PUBLIC dambreak_orchestration PkgConfig::HTTPLIB spdlog::spdlog Threads::Threads)

add_library(dambreak_postgres postgres/connection.cpp postgres/migrations.cpp postgres/pg_job_manager.cpp postgres/pg_study_store.cpp)
target_link_libraries(dambreak_postgres PUBLIC dambreak_service PkgConfig::LIBPQ)

add_library(dambreak_cli cli/case_source.cpp cli/option_values.cpp cli/stability_command.cpp cli/compare_command.cpp cli/study_command.cpp cli/render_command.cpp cli/report_command.cpp)
target_link_libraries(dambreak_cli PUBLIC dambreak_orchestration)

add_executable(dambreak main.cpp cli/run_command.cpp cli/bench_command.cpp cli/serve_command.cpp cli/presets_command.cpp)
target_link_libraries(dambreak PRIVATE dambreak_service dambreak_postgres dambreak_cli)
set_target_properties(dambreak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
