add_library(dambreak_engine
  particles/particle_store.cpp
  neighbours/cell_list.cpp
  scene/case_config.cpp
  scene/scene_builder.cpp
  scene/box_scene_builder.cpp
  scene/scene_geometry.cpp
  scene/fill_relaxation.cpp
  scene/box_faces.cpp
  geometry/polygon.cpp
  geometry/bed_profile.cpp
  cost/case_cost.cpp
  physics/tait_eos.cpp
  physics/sph_rates.cpp
  parallel/block_partials.cpp
  parallel/thread_team.cpp
  parallel/core_round_trip.cpp
  physics/modified_boundary.cpp
  physics/extrapolated_boundary.cpp
  physics/no_penetration.cpp
  physics/particle_shifting.cpp
  physics/sps_stress.cpp
  physics/bed_friction.cpp
  integrators/beeman.cpp
  integrators/symplectic.cpp
  integrators/make_integrator.cpp
  reference/shallow_water.cpp
  reference/martin_moyce.cpp
  reference/buchner.cpp
  reference/hiver_sill.cpp
  reference/gauge_fit.cpp
  reference/spheric_test2.cpp
  reference/decourcy_series.cpp
  observe/free_surface.cpp
  observe/cavities.cpp
  observe/field_samplers.cpp
  observe/sensor_signal.cpp
  observe/recorders.cpp
  observe/series_recorders.cpp
  observe/validation_recorder.cpp
  observe/output_table.cpp
  text/printf_string.cpp
  sim/overtopping.cpp
  sim/stability_guard.cpp
  sim/simulation.cpp)
target_include_directories(dambreak_engine PUBLIC ${PROJECT_SOURCE_DIR})
# The thread team is the engine's one synchronisation: ThreadSanitizer checks it (thread_team_test,
# core_round_trip_test)
# while it leaves the rest of the engine out (CMakeLists.txt above says why).
if(DAMBREAK_SANITIZE STREQUAL "thread")
  set_source_files_properties(parallel/thread_team.cpp parallel/core_round_trip.cpp PROPERTIES COMPILE_OPTIONS "${sanitize_flags}")
endif()
target_link_libraries(dambreak_engine PUBLIC Eigen3::Eigen)
target_link_libraries(dambreak_engine PUBLIC dambreak_openmp)  # empty without OpenMP
