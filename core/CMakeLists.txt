# core: the science, with no DDS. One static library per folder, linked as the layers of the README's layout:
#   common <- plant <- {integrate <- sim, pretension, linearize} <- surrogate <- planners (and qp)
#          <- {paradigms, analysis} <- io <- report <- experiments; sim <- robot; {pretension, sim, linearize} <- identify
# Each layer's link check (below) links that layer whole against the layers it names and nothing above, so a
# call into a higher layer fails the build.
find_package(Threads REQUIRED)
include(GNUInstallDirs)

# The version, from project(), for every program and output that states it.
configure_file(common/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/eyeplant/common/version.hpp @ONLY)

# eyeplant_layer(NAME SOURCES ... DEPENDS ... [LIBRARIES ...]): the library eyeplant_NAME of core/NAME/.
function(eyeplant_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS;LIBRARIES" ${ARGN})
  set(target eyeplant_${name})
  add_library(${target} STATIC ${L_SOURCES})
  eyeplant_build_cheaply(${target})
  set(deps)
  foreach(d IN LISTS L_DEPENDS)
    list(APPEND deps eyeplant_${d})
  endforeach()
  target_link_libraries(${target} PUBLIC ${deps} PRIVATE $<BUILD_INTERFACE:eyeplant_warnings> ${L_LIBRARIES})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY EYEPLANT_LAYER_TARGETS ${target})
  eyeplant_include_link(${CMAKE_CURRENT_SOURCE_DIR}/${name} ${name})
  # the link check: every object of this layer, and only the layers it depends on
  add_executable(${target}_link_check ${PROJECT_SOURCE_DIR}/core/link_check.cpp)
  target_link_libraries(${target}_link_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${target}>")
  set_target_properties(${target}_link_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/link-checks)
  string(JOIN "," uses ${L_DEPENDS})
  set_property(GLOBAL APPEND PROPERTY EYEPLANT_LAYERS "${name}:${uses}")
endfunction()

eyeplant_layer(common SOURCES common/rotation.cpp common/clock.cpp common/hash.cpp common/atomic_file.cpp common/file_lock.cpp common/csv_cells.cpp common/data_dir.cpp
  common/spare_threads.cpp)
set_property(SOURCE common/data_dir.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  EYEPLANT_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/eyeplant")
target_include_directories(eyeplant_common PUBLIC $<BUILD_INTERFACE:${EYEPLANT_INCLUDE_ROOT}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eyeplant_common PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_features(eyeplant_common PUBLIC cxx_std_20)
# a project built against the installed libraries compiles for their instruction set, and is marked with it
# (cmake/isa.cmake)
target_compile_options(eyeplant_common INTERFACE "$<INSTALL_INTERFACE:${EYEPLANT_ISA_FLAGS}>")

eyeplant_layer(plant DEPENDS common
  SOURCES plant/pulley.cpp plant/plant_params.cpp plant/plant_validation.cpp plant/plant_config.cpp plant/plant_state.cpp plant/plant_ranges.cpp
          plant/cable_path.cpp plant/plant_model.cpp plant/cache.cpp plant/plant_perturbation.cpp)
target_link_libraries(eyeplant_plant PUBLIC nlohmann_json::nlohmann_json)

eyeplant_layer(integrate DEPENDS plant
  SOURCES integrate/integrator.cpp integrate/rk4.cpp integrate/cvode.cpp
  LIBRARIES SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)

eyeplant_layer(sim DEPENDS integrate SOURCES sim/simulation.cpp sim/motor_noise.cpp)

eyeplant_layer(pretension DEPENDS plant SOURCES pretension/pretension.cpp pretension/equilibrium_map.cpp LIBRARIES NLopt::nlopt)

eyeplant_layer(linearize DEPENDS plant SOURCES linearize/linearization.cpp linearize/validity.cpp linearize/rhs_jacobian.cpp linearize/rk4_linearization.cpp linearize/tracking_lqr.cpp linearize/tracking_feedback.cpp)

eyeplant_layer(robot DEPENDS sim SOURCES robot/safety.cpp robot/emulated_robot.cpp robot/recording.cpp)

eyeplant_layer(identify DEPENDS pretension sim linearize SOURCES identify/identification_data.cpp identify/fit_parameters.cpp identify/trajectory_residuals.cpp identify/plant_fit.cpp identify/excitation.cpp)

eyeplant_layer(qp DEPENDS common SOURCES qp/box_qp.cpp)

eyeplant_layer(surrogate DEPENDS pretension sim
  SOURCES surrogate/narx.cpp surrogate/rollout.cpp surrogate/training_data.cpp surrogate/training.cpp surrogate/evaluation.cpp
          surrogate/narx_file.cpp surrogate/default_surrogate.cpp surrogate/recorded_data.cpp surrogate/narx_stepper.cpp
          surrogate/physics_check.cpp
  LIBRARIES NLopt::nlopt)

eyeplant_layer(planners DEPENDS surrogate linearize qp
  SOURCES planners/cost_table.cpp planners/cost_evaluation.cpp planners/noise_sensitivity.cpp planners/planner.cpp planners/plan_steps.cpp planners/basis.cpp planners/basis_solve.cpp
          planners/linear/linear_planner.cpp planners/linear/linear_qp.cpp
          planners/planner_kind.cpp planners/shooting/shooting_problem.cpp planners/shooting/gauss_newton.cpp planners/shooting/shooting_planner.cpp planners/narx/narx_dynamics.cpp planners/planner_set.cpp planners/fixation.cpp
          planners/goal_torsion.cpp planners/physics/physics_dynamics.cpp planners/atlas/plan_atlas.cpp planners/atlas/atlas_file.cpp
  LIBRARIES NLopt::nlopt)

eyeplant_layer(execution DEPENDS planners SOURCES execution/execution.cpp execution/saccade.cpp execution/provenance.cpp)

eyeplant_layer(paradigms DEPENDS common SOURCES paradigms/targets.cpp paradigms/paradigms.cpp)

eyeplant_layer(analysis DEPENDS sim
  SOURCES analysis/regression.cpp analysis/saccade_measures.cpp analysis/population.cpp analysis/cross_coupling.cpp
          analysis/direction.cpp analysis/velocity_filter.cpp analysis/main_sequence.cpp analysis/corrective_saccades.cpp
          analysis/fit_results.cpp)
target_link_libraries(eyeplant_analysis PRIVATE GSL::gsl)

eyeplant_layer(io DEPENDS execution analysis
  SOURCES io/csv.cpp io/plan_json.cpp io/saccade_table.cpp io/mat_file.cpp io/view_scene.cpp io/analysis_json.cpp io/experiment_json.cpp io/experiment_files.cpp io/summary_file.cpp io/provenance.cpp io/fit_json.cpp io/run_options.cpp io/sweep_spec_json.cpp io/sweep_json.cpp io/fit_spec_json.cpp
  LIBRARIES PkgConfig::MATIO)

eyeplant_layer(report DEPENDS analysis SOURCES report/gnuplot.cpp report/paradigm_figures.cpp report/experiment_figures.cpp report/sweep_figures.cpp report/held_out_figure.cpp)

eyeplant_layer(experiments DEPENDS io report paradigms
  SOURCES experiments/experiment.cpp experiments/saccade_service.cpp experiments/experiment_run.cpp experiments/experiment_report.cpp experiments/preferred_torsion.cpp experiments/motor_noise.cpp
          experiments/stimulation.cpp experiments/sweep_claims.cpp experiments/sweep_results.cpp
          experiments/fit.cpp experiments/fit_search.cpp experiments/fit_results.cpp
  LIBRARIES NLopt::nlopt GSL::gsl)

# The layers and what each may use, for the test that checks every #include against them (tests/layers.cmake).
get_property(layers GLOBAL PROPERTY EYEPLANT_LAYERS)
string(REPLACE ";" "\n" layers "${layers}")
file(WRITE ${CMAKE_BINARY_DIR}/core-layers.txt "${layers}\n")

# Everything above, for the programs.
add_library(eyeplant_core INTERFACE)
target_link_libraries(eyeplant_core INTERFACE eyeplant_experiments eyeplant_robot eyeplant_identify)
set_target_properties(eyeplant_core PROPERTIES EXPORT_NAME core)

# Installed as the CMake package eyeplant (find_package(eyeplant) gives eyeplant::core), headers under
# include/eyeplant as they lie here.
get_property(layer_targets GLOBAL PROPERTY EYEPLANT_LAYER_TARGETS)
install(TARGETS ${layer_targets} eyeplant_core EXPORT eyeplantTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eyeplant COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/eyeplant/common/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eyeplant/common COMPONENT dev)
