# dodge::evaluation: file formats, (later) scenarios, the policy contract, observations, the
# episode loop, metrics and results.
add_library(dodge_evaluation
  src/csv.cc
  src/dodgedrone.cc
  src/environment_clearance.cc
  src/episode.cc
  src/generator.cc
  src/observation.cc
  src/random.cc
  src/report.cc
  src/run.cc
  src/scenario.cc
  src/static_map.cc
  src/suite.cc
  src/sysid_files.cc
  src/trajectory_files.cc)
add_library(dodge::evaluation ALIAS dodge_evaluation)
dodge_target_defaults(dodge_evaluation)
target_include_directories(dodge_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dodge_evaluation PUBLIC dodge::physics PRIVATE dodge::yaml)
# Built-in environments are found in the source tree unless DODGEBENCH_ASSETS says otherwise.
target_compile_definitions(dodge_evaluation PRIVATE
  DODGE_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  DODGE_SOURCE_SUITE_DIR="${PROJECT_SOURCE_DIR}/benchmark/suites")
find_package(Threads REQUIRED)
target_link_libraries(dodge_evaluation PRIVATE Threads::Threads)
