# One test file per core module.
add_executable(eyeplant_unit_tests
  test_rotation.cpp
  test_plant_geometry.cpp
  test_plant_dynamics.cpp
  test_integrators.cpp
  test_head.cpp
  test_plant_config.cpp
  test_csv.cpp
  test_cli.cpp
  test_pretension.cpp
  test_linearization.cpp
  test_box_qp.cpp
  test_linear_planner.cpp
  plant_helpers.cpp
  surrogate_helpers.cpp
  test_surrogate.cpp
  test_narx_planner.cpp
  test_analysis.cpp
  test_experiments.cpp
  test_mat_file.cpp
  test_robot.cpp
  test_cable_wrapping.cpp
  test_cost_table.cpp
  test_wire.cpp
  test_sessions.cpp
  test_motor_noise.cpp
  test_pulleys.cpp
  test_goal_2d.cpp
  test_physics_planner.cpp
  test_fit.cpp
  test_plan_atlas.cpp
  test_gauss_newton.cpp
  test_tracking_lqr.cpp
  identify_helpers.cpp
  test_identify.cpp
)
target_link_libraries(eyeplant_unit_tests PRIVATE eyeplant_core eyeplant_bridge eyeplant_service eyeplant_warnings GTest::gtest_main
                      PkgConfig::MATIO)
target_compile_definitions(eyeplant_unit_tests PRIVATE EYEPLANT_BIN="$<TARGET_FILE:eyeplant>" EYEPLANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(eyeplant_unit_tests eyeplant)
eyeplant_build_cheaply(eyeplant_unit_tests <gtest/gtest.h>)
# caches (equilibrium maps, surrogates) of the tests stay in the build tree
# ::testing::TempDir() in the build tree: two trees testing at once never share a file
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)
gtest_discover_tests(eyeplant_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache"
  ENVIRONMENT_MODIFICATION "TEST_TMPDIR=set:${CMAKE_BINARY_DIR}/test-tmp")
