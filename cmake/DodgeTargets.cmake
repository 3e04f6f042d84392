# Flags for the project's own targets. Third-party headers come in through imported targets,
# whose include directories CMake marks SYSTEM, so -Werror applies to our code only.
function(dodge_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wconversion -Wsign-conversion -Wdouble-promotion
    -Wformat=2 -Werror)
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()
