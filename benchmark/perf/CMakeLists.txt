add_executable(perf_physics perf_physics.cc)
dodge_target_defaults(perf_physics)
target_link_libraries(perf_physics PRIVATE dodge::physics benchmark::benchmark)
