include(GoogleTest)

add_library(dambreak_test_support INTERFACE)
target_link_libraries(dambreak_test_support INTERFACE dambreak_api GTest::gtest_main)
# support/: the cases, servers and PostgreSQL clusters the tests share.
target_include_directories(dambreak_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# LONG: a gtest filter (a:b:c, wildcards allowed) of the tests labelled `long` instead of `unit`:
# whole violent runs, slow under the sanitizers (measured: docs/performance.md), whose code the
# shorter tests run too. The default suite runs them; the ASan + UBSan pass of `.ci/run` leaves
# them out.
# TIMEOUT: seconds a test of the file may take (ctest's default otherwise).
# The tests mirror the source: engine/, api/, orchestration/, server/ (unit and in-process
# service suites), process/ (the executable as a process), fuzz/, bench/ (benchmarks, not tests).
# dambreak_test(DIR/NAME ...): the executable NAME from DIR/NAME.cpp.
function(dambreak_test path)
  get_filename_component(name ${path} NAME)
  cmake_parse_arguments(TEST "" "LONG;TIMEOUT" "" ${ARGN})
  set(timeout "")
  if(TEST_TIMEOUT)
    set(timeout TIMEOUT ${TEST_TIMEOUT})
  endif()
  add_executable(${name} ${path}.cpp)
  target_link_libraries(${name} PRIVATE dambreak_test_support)
  if(TEST_LONG)
    gtest_discover_tests(${name} TEST_FILTER "-${TEST_LONG}" PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
    gtest_discover_tests(${name} TEST_FILTER "${TEST_LONG}" PROPERTIES LABELS "long" DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "unit" ${timeout} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

dambreak_test(engine/kernels_test)
dambreak_test(engine/geometry_test)
dambreak_test(engine/shaped_scene_test)
# The rest basin on both Adami walls (two 2 s runs): the relaxation and the walls are run by the
# dynamic basin and three_d_test under the sanitizers too.
dambreak_test(engine/shaped_rest_test LONG "ShapedRest.RelaxedWaterRestsOnAdamiWalls")
dambreak_test(engine/fill_relaxation_test)
dambreak_test(engine/slope_dam_break_test)
dambreak_test(engine/bed_friction_test)
dambreak_test(engine/hiver_sill_test)
dambreak_test(engine/spheric_test2_test)
dambreak_test(engine/tait_eos_test)
dambreak_test(engine/shifting_test)
dambreak_test(engine/cell_list_test)
dambreak_test(engine/thread_team_test TIMEOUT 60)  # a lost wake-up hangs: fail it soon
dambreak_test(engine/core_round_trip_test TIMEOUT 60)  # a probe that waits for its partner hangs
dambreak_test(engine/integrators_test)
dambreak_test(engine/shallow_water_test)
dambreak_test(api/case_json_test)
dambreak_test(api/outline_json_test)
target_compile_definitions(case_json_test PRIVATE DAMBREAK_PRESET_DIR="${PROJECT_SOURCE_DIR}/api/presets/cases")
dambreak_test(engine/rest_tank_test)
# The rest tanks on mDBC walls (about 200 s each under ASan): the sanitizers run 3D mDBC walls in
# the dam break between their slip side walls.
dambreak_test(engine/three_d_test LONG "ThreeD.BoxTankStaysAtRestOnModifiedSlipWalls:ThreeD.BoxTankStaysAtRestOnModifiedNoSlipWalls")
dambreak_test(engine/no_penetration_test)
dambreak_test(engine/overtopping_test)
dambreak_test(engine/dam_break_test LONG DamBreak.BuchnerP1AndP2OnTheFaceOfModifiedWalls)
# Under ASan the mDBC no-slip run on the solid obstacle and the repulsive run on the perforated one stay.
dambreak_test(engine/violent_break_test LONG "ViolentBreak.SolidObstacleModifiedSlipWalls:ViolentBreak.SolidObstacleDynamicWalls:ViolentBreak.SolidObstacleDynamicWallsWithShifting:ViolentBreak.SolidObstacleRepulsiveWalls:ViolentBreak.PerforatedObstacleDynamicWalls")
dambreak_test(engine/guard_test)
dambreak_test(engine/reproducibility_test LONG Reproducibility.TwoRunsOfAViolentCaseAreBitIdentical)
dambreak_test(orchestration/study_test)
target_link_libraries(study_test PRIVATE dambreak_orchestration)
dambreak_test(engine/sensor_signal_test)
dambreak_test(engine/viscosity_test)
dambreak_test(engine/pair_precision_test)
dambreak_test(engine/riemann_pressure_test)
dambreak_test(engine/observables_test LONG "Observables.BuchnerWallPressure:Observables.BuchnerLoadMatchesAFinePublishedSolutionAtEachHeight")
dambreak_test(api/pictures_test)
# The service in process, over real HTTP on loopback, one suite a resource.
foreach(suite service_jobs_test service_results_test service_studies_test service_http_test service_retention_test)
  dambreak_test(server/${suite})
  target_link_libraries(${suite} PRIVATE dambreak_service dambreak_postgres)
  target_compile_definitions(${suite} PRIVATE DAMBREAK_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
dambreak_test(server/http_connections_test)
target_link_libraries(http_connections_test PRIVATE dambreak_service)
dambreak_test(server/stored_results_test)
target_link_libraries(stored_results_test PRIVATE dambreak_service)
dambreak_test(server/logger_test)
target_link_libraries(logger_test PRIVATE dambreak_service)
dambreak_test(server/client_pacer_test)
target_link_libraries(client_pacer_test PRIVATE dambreak_service dambreak_postgres)
dambreak_test(server/shared_store_test)
target_link_libraries(shared_store_test PRIVATE dambreak_service dambreak_postgres)
target_compile_definitions(shared_store_test PRIVATE DAMBREAK_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Soak: 200 jobs from several clients over loopback, bounded in time (label soak).
add_executable(soak_test server/soak_test.cpp)
target_link_libraries(soak_test PRIVATE dambreak_test_support dambreak_service dambreak_postgres)
gtest_discover_tests(soak_test PROPERTIES LABELS "soak" DISCOVERY_TIMEOUT 60 TIMEOUT 1300)

# Benchmark, not a test: slowdown of a running job while 8 clients poll it.
add_executable(poll_slowdown_bench bench/poll_slowdown.cpp)
target_link_libraries(poll_slowdown_bench PRIVATE dambreak_service dambreak_postgres)

# Quick subset of the stability sweep (label stability).
add_executable(stability_test orchestration/stability_test.cpp)
target_link_libraries(stability_test PRIVATE dambreak_test_support dambreak_orchestration)
gtest_discover_tests(stability_test PROPERTIES LABELS "stability" DISCOVERY_TIMEOUT 60)

# The report's scorecard of issue 8's goals (orchestration/report), on result JSON made by hand.
add_executable(report_scorecard_test orchestration/report_scorecard_test.cpp)
target_link_libraries(report_scorecard_test PRIVATE dambreak_test_support dambreak_orchestration)
gtest_discover_tests(report_scorecard_test PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# The command line, end to end: a preset runs and prints its validation.
add_test(NAME cli_run_martin_moyce
         COMMAND ${CMAKE_COMMAND} -DDAMBREAK=$<TARGET_FILE:dambreak> -P ${CMAKE_CURRENT_SOURCE_DIR}/process/cli_run.cmake)
set_tests_properties(cli_run_martin_moyce PROPERTIES LABELS "unit")

# The service as a process: the README's curl session as written, and recovery after kill -9.
add_test(NAME serve_process COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/process/serve_process_test.sh $<TARGET_FILE:dambreak> ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(serve_process PROPERTIES LABELS "unit" RUN_SERIAL TRUE TIMEOUT 300)
add_test(NAME shared_store_process COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/process/shared_store_process_test.sh $<TARGET_FILE:dambreak> ${CMAKE_CURRENT_SOURCE_DIR}/support/postgres_cluster.sh)
set_tests_properties(shared_store_process PROPERTIES LABELS "unit" RUN_SERIAL TRUE TIMEOUT 400 SKIP_RETURN_CODE 77)
# GET /metrics read by Debian's Prometheus text parser (python3-prometheus-client).
add_test(NAME metrics_scrape COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process/metrics_scrape.py $<TARGET_FILE:dambreak>)
set_tests_properties(metrics_scrape PROPERTIES LABELS "unit" TIMEOUT 120)
# 2,000 idle and 200 trickling connections from one address lock no other client out (label
# soak: a load test, run alone so that its timings are its own).
add_test(NAME connection_flood COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process/connection_flood.py $<TARGET_FILE:dambreak>)
set_tests_properties(connection_flood PROPERTIES LABELS "soak" RUN_SERIAL TRUE TIMEOUT 180 SKIP_RETURN_CODE 77)
# 1,000 jobs through a server with --retain-bytes: its folder stays within 10 % of the limit and
# no job is deleted before it ends (its JSON log says; label soak).
add_test(NAME retention_soak COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process/retention_soak.py $<TARGET_FILE:dambreak>)
set_tests_properties(retention_soak PROPERTIES LABELS "soak" RUN_SERIAL TRUE TIMEOUT 300)
# A job of 301 frames: the server writes about its folder's bytes, each frame once (label soak: a
# few seconds of work, long under the sanitizers).
add_test(NAME frames_written_once COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process/frames_written_once.py $<TARGET_FILE:dambreak>)
set_tests_properties(frames_written_once PROPERTIES LABELS "soak" TIMEOUT 300)
# dambreak serve --log-format json: every line one JSON object, with the events' fields.
add_test(NAME json_logs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process/json_logs.py $<TARGET_FILE:dambreak>)
set_tests_properties(json_logs PROPERTIES LABELS "unit" TIMEOUT 120)
# ParaView frames read back by meshio (python3-meshio, for /usr/bin/python3).
add_test(NAME vtk_read_back COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process/vtk_read_back.py $<TARGET_FILE:dambreak>)
set_tests_properties(vtk_read_back PROPERTIES LABELS "unit" TIMEOUT 120)

# Fine-resolution runs: `cmake -DDAMBREAK_VALIDATION=ON`, then `ctest -L validation`.
option(DAMBREAK_VALIDATION "Build the fine-resolution validation tests" OFF)
if(DAMBREAK_VALIDATION)
  add_executable(validation_test engine/validation_test.cpp)
  target_link_libraries(validation_test PRIVATE dambreak_test_support)
  gtest_discover_tests(validation_test PROPERTIES LABELS "validation" DISCOVERY_TIMEOUT 60)
endif()

# libFuzzer on the case parser and on raw HTTP requests (clang build, `cmake --preset fuzz`),
# 60 s each by default; finds are kept in fuzz/regressions/KIND and replayed first.
if(DAMBREAK_FUZZ)
  set(DAMBREAK_FUZZ_SECONDS 60 CACHE STRING "Seconds of fuzzing in each fuzz test")
  # The seeds come from `dambreak presets`: this build's dambreak, or one built elsewhere (.ci/run
  # passes the release build's, which spares this tree the command line and the PostgreSQL store).
  set(DAMBREAK_FUZZ_CLI "" CACHE FILEPATH "A dambreak binary whose presets seed the fuzzers (default: this build's)")
  set(seed_cli $<TARGET_FILE:dambreak>)
  if(DAMBREAK_FUZZ_CLI)
    set(seed_cli ${DAMBREAK_FUZZ_CLI})
  endif()
  foreach(kind case_parser http_request)
    add_executable(${kind}_fuzz fuzz/${kind}_fuzz.cpp)
    target_link_options(${kind}_fuzz PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_${kind} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${kind} $<TARGET_FILE:${kind}_fuzz> ${seed_cli} ${DAMBREAK_FUZZ_SECONDS})
    set_tests_properties(fuzz_${kind} PROPERTIES LABELS "fuzz" TIMEOUT 600)
  endforeach()
  target_link_libraries(case_parser_fuzz PRIVATE dambreak_api)
  target_link_libraries(http_request_fuzz PRIVATE dambreak_service)
endif()
