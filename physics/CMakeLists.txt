# dodge::physics: vehicle parameters, the quadrotor model, (later) geometry, the collision world,
# mesh loading and system identification.

# Vehicle presets (assets/vehicles/*.yaml) are compiled in; editing one re-runs CMake.
file(GLOB preset_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/vehicles/*.yaml)
list(SORT preset_files)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${preset_files})
set(DODGE_PRESET_ENTRIES "")
foreach(file IN LISTS preset_files)
  get_filename_component(preset_name ${file} NAME_WE)
  file(READ ${file} preset_text)
  string(APPEND DODGE_PRESET_ENTRIES
         "    {\"${preset_name}\", R\"dodge_preset(${preset_text})dodge_preset\"},\n")
endforeach()
configure_file(src/vehicle_presets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/vehicle_presets.cc @ONLY)

# The strict YAML reader every YAML format of the project goes through (yaml/). It is a helper
# target, not part of any library's interface: physics, evaluation and training link it PRIVATE
# and no public header includes it, so yaml-cpp stays out of the public headers. (It reads
# physics/include only for errors.h, which is header-only.)
add_library(dodge_yaml STATIC yaml/yaml_reader.cc)
add_library(dodge::yaml ALIAS dodge_yaml)
dodge_target_defaults(dodge_yaml)
target_include_directories(dodge_yaml
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/yaml/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dodge_yaml PUBLIC yaml-cpp Eigen3::Eigen)

add_library(dodge_physics
  src/collision_world.cc
  src/libraries.cc
  src/mesh_loading.cc
  src/motion.cc
  src/quadrotor.cc
  src/shapes.cc
  src/simulation.cc
  src/sysid.cc
  src/thrust_stand.cc
  src/tracking.cc
  src/vehicle.cc
  ${CMAKE_CURRENT_BINARY_DIR}/vehicle_presets.cc)
add_library(dodge::physics ALIAS dodge_physics)
dodge_target_defaults(dodge_physics)
target_include_directories(dodge_physics
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Eigen is in the public types.
target_link_libraries(dodge_physics
  PUBLIC Eigen3::Eigen
  PRIVATE dodge::yaml PkgConfig::BULLET fcl assimp::assimp Ceres::ceres)
target_compile_definitions(dodge_physics PRIVATE DODGE_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
