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
  src/yaml_reader.cc
  ${CMAKE_CURRENT_BINARY_DIR}/vehicle_presets.cc)
add_library(dodge::physics ALIAS dodge_physics)
dodge_target_defaults(dodge_physics)
target_include_directories(dodge_physics
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Eigen is in the public types; yaml-cpp is public because YamlFields (the strict reader every
# YAML format of the project goes through) takes YAML::Node.
target_link_libraries(dodge_physics
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE PkgConfig::BULLET fcl assimp::assimp Ceres::ceres)
target_compile_definitions(dodge_physics PRIVATE DODGE_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
