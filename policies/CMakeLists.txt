# dodge::policies: built-in policies, the TorchScript and plugin loaders. It does not link
# LibTorch: torch_module.cc opens LibTorch's module (dodge_policies_torch below, linked into
# libdodgebench_torch.so by training/CMakeLists.txt) when a TorchScript archive is loaded.
add_library(dodge_policies src/archive.cc src/torch_runtime.cc src/builtin.cc src/lookahead.cc src/load.cc src/plugin.cc
  src/torch_module.cc src/fast_kernels.cc src/feature_policy.cc
  src/planning/candidate_fan.cc src/planning/lookahead_fan.cc src/planning/feature_stage.cc)
add_library(dodge::policies ALIAS dodge_policies)
# The fast path's kernels give the same bits for every instruction set (fast_kernels.h): no fused
# multiply-add, even in a build for a CPU that has it; -fno-trapping-math lets GCC turn the
# clamps into vector min/max (it changes no result, only what may raise a floating-point flag).
set_source_files_properties(src/fast_kernels.cc PROPERTIES
                            COMPILE_OPTIONS "-ffp-contract=off;-fno-trapping-math")
dodge_target_defaults(dodge_policies)
target_include_directories(dodge_policies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dodge_policies PUBLIC dodge::evaluation PRIVATE ${CMAKE_DL_LIBS} yaml-cpp ZLIB::ZLIB)
set_property(SOURCE src/torch_module.cc APPEND PROPERTY COMPILE_DEFINITIONS
             DODGE_TORCH_VERSION="${Torch_VERSION}")

# The policies' LibTorch side, for LibTorch's module only: the TorchScript loader and runtime.
add_library(dodge_policies_torch OBJECT src/torchscript.cc src/torch_entry.cc)
dodge_target_defaults(dodge_policies_torch)
target_link_libraries(dodge_policies_torch PRIVATE dodge_policies ${TORCH_LIBRARIES} yaml-cpp)
# Torch's headers trip our warning set; include them as system headers.
target_include_directories(dodge_policies_torch SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})

# The example C plugin (also what the tests load), and one built for a wrong ABI version.
add_library(dodge_example_plugin MODULE examples/example_plugin.c)
target_include_directories(dodge_example_plugin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dodge_example_plugin PRIVATE m)
set_target_properties(dodge_example_plugin PROPERTIES OUTPUT_NAME example_policy PREFIX lib
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_library(dodge_example_plugin_v99 MODULE examples/example_plugin.c)
target_include_directories(dodge_example_plugin_v99 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(dodge_example_plugin_v99 PRIVATE EXAMPLE_ABI_VERSION=99)
target_link_libraries(dodge_example_plugin_v99 PRIVATE m)
set_target_properties(dodge_example_plugin_v99 PROPERTIES OUTPUT_NAME example_policy_v99 PREFIX lib
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The worker process that runs a plug-in out of process (plugin.cc, plugin_worker.cc): the C++
# runtime and libdl only, no LibTorch or OpenBLAS, so that it starts in a few milliseconds.
# It is built and installed beside dodgebench (build/bin, bin); the loader looks there, beside
# the Python module (python/CMakeLists.txt installs it there too) and at the build path below.
find_package(Threads REQUIRED)
add_executable(dodgebench-plugin-worker src/plugin_worker.cc)
target_include_directories(dodgebench-plugin-worker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(dodgebench-plugin-worker PRIVATE
  -Wall -Wextra -Wpedantic -Wshadow -Wold-style-cast -Wconversion -Wsign-conversion -Werror)
target_link_libraries(dodgebench-plugin-worker PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
add_dependencies(dodge_policies dodgebench-plugin-worker)
install(TARGETS dodgebench-plugin-worker RUNTIME DESTINATION bin)  # beside dodgebench
set_property(SOURCE src/plugin.cc APPEND PROPERTY COMPILE_DEFINITIONS
             DODGE_PLUGIN_WORKER_BUILD_PATH="$<TARGET_FILE:dodgebench-plugin-worker>")
