# core: the science (plant, integrators, simulation, I/O). No DDS in here.
add_library(eyeplant_core STATIC
  common/rotation.cpp
  plant/plant_params.cpp
  plant/plant_validation.cpp
  plant/plant_config.cpp
  plant/plant_state.cpp
  plant/cable_path.cpp
  plant/plant_model.cpp
  integrate/integrator.cpp
  integrate/rk4.cpp
  integrate/cvode.cpp
  sim/simulation.cpp
  io/csv.cpp
  pretension/pretension.cpp
  pretension/equilibrium_map.cpp
  common/cache.cpp
  linearize/linearization.cpp
  linearize/validity.cpp
  qp/box_qp.cpp
  planners/planner.cpp
  planners/plan_steps.cpp
  planners/basis.cpp
  planners/execution.cpp
  planners/linear/linear_planner.cpp
  planners/linear/linear_qp.cpp
  paradigms/targets.cpp
  io/plan_json.cpp
  surrogate/narx.cpp
  surrogate/rollout.cpp
  surrogate/training_data.cpp
  surrogate/training.cpp
  surrogate/evaluation.cpp
  surrogate/narx_file.cpp
  surrogate/default_surrogate.cpp
  surrogate/recorded_data.cpp
  planners/narx/narx_planner.cpp
  planners/narx/narx_objective.cpp
  planners/planner_set.cpp
  io/saccade_table.cpp
  analysis/regression.cpp
  analysis/saccade_measures.cpp
  analysis/population.cpp
  analysis/cross_coupling.cpp
  analysis/direction.cpp
  paradigms/paradigms.cpp
  experiments/experiment.cpp
  experiments/preferred_torsion.cpp
  experiments/stimulation.cpp
  io/mat_file.cpp
  io/gnuplot.cpp
  robot/safety.cpp
  robot/emulated_robot.cpp
)
target_include_directories(eyeplant_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eyeplant_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE eyeplant_warnings NLopt::nlopt PkgConfig::MATIO SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
target_compile_features(eyeplant_core PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(eyeplant_core PUBLIC Threads::Threads)
