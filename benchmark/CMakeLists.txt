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
  src/cmd_report.cc
  src/report_assets.cc
  src/cmd_run.cc
  src/cmd_scenario.cc
  src/cmd_simulate.cc
  src/cmd_train.cc
  src/cmd_version.cc)
dodge_target_defaults(dodgebench)
target_link_libraries(dodgebench PRIVATE dodge::physics dodge::evaluation dodge::policies dodge::training
                                         CLI11::CLI11 yaml-cpp)
add_dependencies(dodgebench dodge_git_commit)
# LibTorch's module (training/CMakeLists.txt), opened when a command needs LibTorch; installed
# beside the tool (PREFIX/lib/dodgebench/).
add_dependencies(dodgebench dodgebench_torch)
install(TARGETS dodgebench RUNTIME DESTINATION bin)
target_sources(dodgebench PRIVATE src/mpi.cc)
if(MPI_C_FOUND)
  target_link_libraries(dodgebench PRIVATE MPI::MPI_C)
  target_compile_definitions(dodgebench PRIVATE DODGE_WITH_MPI=1)
else()
  message(STATUS "MPI not found: `dodgebench` runs in one process (mpirun is not supported)")
endif()
target_include_directories(dodgebench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(dodgebench PRIVATE DODGE_VERSION="${PROJECT_VERSION}")

# The report's browser code (web/) is built by its own npm build into one bundle, which the
# executable carries (report_assets.cc). web/node_modules comes from `npm ci` (setup.sh).
find_program(DODGE_NODE node)
if(NOT DODGE_NODE)
  message(FATAL_ERROR "node not found: run ./setup.sh --deps-only (it installs nodejs and npm)")
endif()
set(DODGE_WEB_DIR ${PROJECT_SOURCE_DIR}/web)
set(DODGE_WEB_OUT ${CMAKE_CURRENT_BINARY_DIR}/web)
file(GLOB DODGE_WEB_SOURCES CONFIGURE_DEPENDS ${DODGE_WEB_DIR}/src/*)
add_custom_command(
  OUTPUT ${DODGE_WEB_OUT}/dodgebench-report.js ${DODGE_WEB_OUT}/index.html
  COMMAND ${DODGE_NODE} ${DODGE_WEB_DIR}/build.mjs --out ${DODGE_WEB_OUT}
  DEPENDS ${DODGE_WEB_SOURCES} ${DODGE_WEB_DIR}/build.mjs ${DODGE_WEB_DIR}/package-lock.json
  WORKING_DIRECTORY ${DODGE_WEB_DIR}
  COMMENT "Bundling the report's browser code (web/)"
  VERBATIM)
add_custom_target(dodge_report_web DEPENDS ${DODGE_WEB_OUT}/dodgebench-report.js)
add_dependencies(dodgebench dodge_report_web)
set(DODGE_REPORT_FILES ${DODGE_WEB_OUT}/dodgebench-report.js ${DODGE_WEB_OUT}/index.html
                       ${CMAKE_CURRENT_SOURCE_DIR}/report/plots.py)
set_source_files_properties(src/report_assets.cc PROPERTIES
  OBJECT_DEPENDS "${DODGE_REPORT_FILES}"
  COMPILE_DEFINITIONS "DODGE_REPORT_BUNDLE_JS=\"${DODGE_WEB_OUT}/dodgebench-report.js\";DODGE_REPORT_INDEX_HTML=\"${DODGE_WEB_OUT}/index.html\";DODGE_REPORT_PLOTS_PY=\"${CMAKE_CURRENT_SOURCE_DIR}/report/plots.py\"")

if(DODGE_BUILD_PERF)
  add_subdirectory(perf)
endif()

# The generator of the built-in environments (assets/environments/ is its committed output).
find_package(ZLIB REQUIRED)
add_executable(make_environments tools/make_environments.cc)
dodge_target_defaults(make_environments)
target_link_libraries(make_environments PRIVATE dodge::physics dodge::evaluation
                                               PkgConfig::BULLET ZLIB::ZLIB)
