add_executable(perf_physics perf_physics.cc)
dodge_target_defaults(perf_physics)
target_link_libraries(perf_physics PRIVATE dodge::physics benchmark::benchmark)

add_executable(perf_collision perf_collision.cc)
dodge_target_defaults(perf_collision)
target_link_libraries(perf_collision PRIVATE dodge::physics benchmark::benchmark)
