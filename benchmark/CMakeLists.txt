# The `dodgebench` command-line tool and the performance benchmarks.
add_custom_target(dodge_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/WriteGitCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h
  COMMENT "Recording the git commit")

add_executable(dodgebench
  src/main.cc
  src/cmd_compare_modes.cc
  src/cmd_dodgedrone.cc
  src/cmd_fit.cc
  src/cmd_generate.cc
  src/cmd_run.cc
  src/cmd_scenario.cc
  src/cmd_simulate.cc
  src/cmd_train.cc
  src/cmd_version.cc)
dodge_target_defaults(dodgebench)
target_link_libraries(dodgebench PRIVATE dodge::physics dodge::evaluation dodge::policies dodge::training
                                         CLI11::CLI11)
add_dependencies(dodgebench dodge_git_commit)
target_include_directories(dodgebench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(dodgebench PRIVATE DODGE_VERSION="${PROJECT_VERSION}")

if(DODGE_BUILD_PERF)
  add_subdirectory(perf)
endif()

# The generator of the built-in environments (assets/environments/ is its committed output).
find_package(ZLIB REQUIRED)
add_executable(make_environments tools/make_environments.cc)
dodge_target_defaults(make_environments)
target_link_libraries(make_environments PRIVATE dodge::physics dodge::evaluation
                                               PkgConfig::BULLET ZLIB::ZLIB)
