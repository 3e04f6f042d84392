add_executable(perf_physics perf_physics.cc)
dodge_target_defaults(perf_physics)
target_link_libraries(perf_physics PRIVATE dodge::physics benchmark::benchmark)

add_executable(perf_collision perf_collision.cc)
dodge_target_defaults(perf_collision)
target_link_libraries(perf_collision PRIVATE dodge::physics benchmark::benchmark)

add_executable(perf_scenarios perf_scenarios.cc)
dodge_target_defaults(perf_scenarios)
target_link_libraries(perf_scenarios PRIVATE dodge::evaluation benchmark::benchmark)
target_compile_definitions(perf_scenarios PRIVATE DODGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(perf_episodes perf_episodes.cc)
dodge_target_defaults(perf_episodes)
target_link_libraries(perf_episodes PRIVATE dodge::policies benchmark::benchmark)
target_compile_definitions(perf_episodes PRIVATE DODGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The candidate head's kernels are timed alone as well (policies/src/fast_kernels.h).
target_include_directories(perf_episodes PRIVATE ${PROJECT_SOURCE_DIR}/policies/src)

add_executable(perf_training perf_training.cc)
dodge_target_defaults(perf_training)
target_link_libraries(perf_training PRIVATE dodge::training benchmark::benchmark)
# Both open LibTorch's module (training/CMakeLists.txt) for the archives they load.
add_dependencies(perf_episodes dodgebench_torch)
add_dependencies(perf_training dodgebench_torch)

add_executable(perf_plugin perf_plugin.cc)
dodge_target_defaults(perf_plugin)
target_link_libraries(perf_plugin PRIVATE dodge::policies benchmark::benchmark)
target_compile_definitions(perf_plugin PRIVATE DODGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               DODGE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/lib")
add_dependencies(perf_plugin dodge_example_plugin)
