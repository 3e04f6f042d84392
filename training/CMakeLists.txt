# dodge::training: vectorised training environments on the evaluator's episode code, the
# thesis' reward, PPO (teacher) and DAgger (student) with LibTorch. It does not link LibTorch:
# TrainTeacher, TrainStudent and Gae (train_module.cc) open LibTorch's module, below.
find_package(Threads REQUIRED)
add_library(dodge_training src/env.cc src/config.cc src/archive_metadata.cc src/train_module.cc)
add_library(dodge::training ALIAS dodge_training)
dodge_target_defaults(dodge_training)
target_include_directories(dodge_training PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dodge_training PUBLIC dodge::evaluation dodge::policies PRIVATE
                                                dodge::yaml Threads::Threads)

# Training's LibTorch side, for LibTorch's module only: PPO and DAgger.
add_library(dodge_training_torch OBJECT src/ppo.cc src/dagger.cc src/torch_entry.cc)
dodge_target_defaults(dodge_training_torch)
target_link_libraries(dodge_training_torch PRIVATE dodge_training ${TORCH_LIBRARIES} dodge::yaml
                                                   Threads::Threads)
target_include_directories(dodge_training_torch SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})

# LibTorch's module, libdodgebench_torch.so (policies/include/dodge/policies/torch_module.h): the
# policies' and training's LibTorch sides with their own copy of our static libraries, opened with
# dlopen by dodgebench, the Python module, the tests and the benchmarks when they need LibTorch,
# so that the others do not pay LibTorch's start-up. It is found relative to the binary that opens
# it: build/lib/dodgebench/ beside build/bin/, PREFIX/lib/dodgebench/ beside PREFIX/bin/.
add_library(dodgebench_torch MODULE)
# OpenBLAS first, as in every executable (dodge_target_defaults), so that LibTorch's sgemm_ is
# OpenBLAS's whichever binary opens the module (the Python extension links ATLAS for Ceres).
if(DODGE_OPENBLAS)
  target_link_libraries(dodgebench_torch PRIVATE "-Wl,--no-as-needed,${DODGE_OPENBLAS}"
                                                 -Wl,--as-needed)
endif()
target_link_libraries(dodgebench_torch PRIVATE dodge_policies_torch dodge_training_torch
                                               dodge::training dodge::policies ${TORCH_LIBRARIES})
# Our static libraries' symbols stay inside the module (it exports only its entry points), and
# every symbol it needs must be found when it is linked, not when it is opened (but in a
# sanitizer build, whose runtime the executable brings).
target_link_options(dodgebench_torch PRIVATE -Wl,--exclude-libs,ALL)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  target_link_options(dodgebench_torch PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(dodgebench_torch PROPERTIES PREFIX lib OUTPUT_NAME dodgebench_torch
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/dodgebench)
install(TARGETS dodgebench_torch LIBRARY DESTINATION lib/dodgebench)
