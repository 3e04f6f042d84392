# dodge::training: vectorised training environments on the evaluator's episode code, the
# thesis' reward, PPO (teacher) and DAgger (student) with LibTorch.
find_package(Threads REQUIRED)
add_library(dodge_training src/env.cc src/config.cc src/archive_metadata.cc src/ppo.cc src/dagger.cc)
add_library(dodge::training ALIAS dodge_training)
dodge_target_defaults(dodge_training)
target_include_directories(dodge_training PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dodge_training PUBLIC dodge::evaluation dodge::policies PRIVATE
                                                ${TORCH_LIBRARIES} dodge::yaml Threads::Threads)
target_include_directories(dodge_training SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
