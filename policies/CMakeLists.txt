# dodge::policies: built-in policies, the TorchScript and plugin loaders, training (LibTorch).
add_library(dodge_policies src/torch_runtime.cc src/builtin.cc src/load.cc src/plugin.cc
  src/torchscript.cc)
add_library(dodge::policies ALIAS dodge_policies)
dodge_target_defaults(dodge_policies)
target_include_directories(dodge_policies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dodge_policies PUBLIC dodge::evaluation PRIVATE ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS}
                                                yaml-cpp)
# Torch's headers trip our warning set; include them as system headers.
target_include_directories(dodge_policies SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
