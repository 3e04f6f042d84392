# One GoogleTest executable per area, mirroring the source folders.
include(GoogleTest)

function(dodge_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  dodge_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DODGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DODGE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dodge_test(test_physics
  SOURCES physics/quadrotor_test.cc physics/vehicle_test.cc physics/autodiff_test.cc
          physics/libraries_test.cc physics/reference_model_test.cc
          physics/motion_test.cc physics/collision_world_test.cc
          physics/mesh_test.cc physics/thrust_stand_test.cc
          physics/sysid_test.cc physics/mesh_sharing_test.cc
  LIBS dodge::physics Ceres::ceres yaml-cpp)
dodge_test(test_evaluation
  SOURCES evaluation/csv_test.cc evaluation/trajectory_files_test.cc evaluation/scenario_test.cc
          evaluation/dodgedrone_test.cc evaluation/generator_test.cc
          evaluation/suite_test.cc evaluation/environments_test.cc
          evaluation/observation_test.cc evaluation/episode_test.cc
          evaluation/report_test.cc evaluation/static_map_test.cc
          evaluation/environment_clearance_test.cc
  LIBS dodge::evaluation)
# The placement grid's test reads the evaluation layer's private header.
target_include_directories(test_evaluation PRIVATE ${PROJECT_SOURCE_DIR}/evaluation/src)
dodge_test(test_policies
  SOURCES policies/torch_runtime_test.cc policies/policies_test.cc policies/fast_kernels_test.cc
          policies/feature_stage_test.cc
          policies/shipped_results_test.cc policies/plugin_process_test.cc
          policies/archive_test.cc
  LIBS dodge::policies ${TORCH_LIBRARIES})
target_include_directories(test_policies SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
# The kernels' test compares them bit for bit with plain sums: no fused multiply-add in either.
set_source_files_properties(policies/fast_kernels_test.cc PROPERTIES
                            COMPILE_OPTIONS "-ffp-contract=off")
target_include_directories(test_policies PRIVATE ${PROJECT_SOURCE_DIR}/policies/src)
target_compile_definitions(test_policies PRIVATE DODGE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/lib")
# The static-map test plug-in: declared and exported, declared only, exported only.
foreach(variant IN ITEMS "map_policy;1;1" "map_policy_undeclared;0;1" "map_policy_unexported;1;0")
  list(GET variant 0 plugin_name)
  list(GET variant 1 declared)
  list(GET variant 2 exported)
  add_library(${plugin_name} MODULE policies/plugins/map_plugin.c)
  target_include_directories(${plugin_name} PRIVATE ${PROJECT_SOURCE_DIR}/policies/include)
  target_compile_definitions(${plugin_name} PRIVATE MAP_DECLARED=${declared} MAP_EXPORTED=${exported})
  set_target_properties(${plugin_name} PROPERTIES PREFIX lib
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  add_dependencies(test_policies ${plugin_name})
endforeach()
add_dependencies(test_policies dodge_example_plugin dodge_example_plugin_v99)
# The TorchScript loader is in LibTorch's module (training/CMakeLists.txt), opened from
# build/lib/dodgebench/; the test itself links LibTorch to write archives.
add_dependencies(test_policies dodgebench_torch)
# The misbehaving test plug-in, one library per way to misbehave (plugins/misbehaving_plugin.c):
# libmisbehaving_<name>.so; the tests of both executables load them.
set(dodge_misbehaving_plugins good segv abort exit sleep sleep_first null_metadata nan fail
    sleep_create alloc)
foreach(name IN LISTS dodge_misbehaving_plugins)
  list(FIND dodge_misbehaving_plugins ${name} mode)
  add_library(misbehaving_${name} MODULE policies/plugins/misbehaving_plugin.c)
  target_include_directories(misbehaving_${name} PRIVATE ${PROJECT_SOURCE_DIR}/policies/include)
  target_compile_definitions(misbehaving_${name} PRIVATE PLUGIN_MODE=${mode})
  target_link_libraries(misbehaving_${name} PRIVATE m)
  set_target_properties(misbehaving_${name} PROPERTIES PREFIX lib
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  list(APPEND dodge_misbehaving_targets misbehaving_${name})
endforeach()
add_dependencies(test_policies ${dodge_misbehaving_targets})
dodge_test(test_cli
  SOURCES benchmark/cli_test.cc benchmark/scale_out_test.cc benchmark/run_folder_test.cc
  LIBS dodge::evaluation)
add_dependencies(test_cli dodgebench)
# The runs over mpirun need a build with MPI; without, those tests say they are skipped.
if(MPI_C_FOUND)
  set(DODGE_TEST_MPIEXEC ${MPIEXEC_EXECUTABLE})
endif()
target_compile_definitions(test_cli PRIVATE DODGEBENCH_BIN="$<TARGET_FILE:dodgebench>"
                                            DODGE_MPIEXEC="${DODGE_TEST_MPIEXEC}")
# Runs with misbehaving plug-ins (benchmark/plugin_run_test.cc).
target_sources(test_cli PRIVATE benchmark/plugin_run_test.cc)
add_dependencies(test_cli dodge_example_plugin map_policy ${dodge_misbehaving_targets})
target_compile_definitions(test_cli PRIVATE DODGE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/lib")

# The committed environments are exactly what their generator writes.
add_test(NAME Environments.AreReproducible
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:make_environments>
          -DEXPECTED=${PROJECT_SOURCE_DIR}/assets/environments
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/environments_check
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_environments.cmake)
# The Python module (python/tests, pytest) against the C++ environment it wraps.
add_test(NAME Python.VecEnv
  COMMAND ${DODGE_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
set_tests_properties(Python.VecEnv PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;DODGEBENCH_BIN=$<TARGET_FILE:dodgebench>")

dodge_test(test_training
  SOURCES training/training_test.cc
  LIBS dodge::training dodge::policies yaml-cpp)
add_dependencies(test_training dodgebench_torch)
# Data-parallel training's pieces (training/src/data_parallel.h), two ranks simulated by threads.
dodge_test(test_data_parallel
  SOURCES training/data_parallel_test.cc
  LIBS dodge::training ${TORCH_LIBRARIES})
target_include_directories(test_data_parallel PRIVATE ${PROJECT_SOURCE_DIR}/training/src)
target_include_directories(test_data_parallel SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})

# The report in a real browser (web/tests/, playwright-core driving Debian's chromium), and its
# PNG script through matplotlib.
add_test(NAME Report.Browser
  COMMAND ${DODGE_NODE} --test ${PROJECT_SOURCE_DIR}/web/tests/
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web)
set_tests_properties(Report.Browser PROPERTIES
  ENVIRONMENT "DODGEBENCH=$<TARGET_FILE:dodgebench>" TIMEOUT 300)

# The documentation checks (tests/docs/).
add_subdirectory(docs)
