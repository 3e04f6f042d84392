# The Python module `dodgebench` (pybind11): build/python/dodgebench/ holds the package, so
# PYTHONPATH=build/python imports it from the build tree; `cmake --install` puts it beside the
# interpreter's site packages. It is built against Debian's Python 3 (/usr/bin/python3), the one
# with Debian's NumPy and PyTorch, unless Python3_EXECUTABLE says otherwise.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(DODGE_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "the Python the module is built for")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 REQUIRED CONFIG)

pybind11_add_module(dodgebench_python MODULE src/module.cc)
dodge_target_defaults(dodgebench_python)
target_link_libraries(dodgebench_python PRIVATE dodge::training dodge::policies)
set(DODGE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/dodgebench)
set_target_properties(dodgebench_python PROPERTIES OUTPUT_NAME _dodgebench
                      LIBRARY_OUTPUT_DIRECTORY ${DODGE_PYTHON_DIR})

# The package's Python files, copied next to the extension.
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dodgebench/*.py)
set(copied "")
foreach(source IN LISTS python_sources)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${DODGE_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${source} ${DODGE_PYTHON_DIR}/${name}
                     DEPENDS ${source})
  list(APPEND copied ${DODGE_PYTHON_DIR}/${name})
endforeach()
add_custom_target(dodgebench_python_files ALL DEPENDS ${copied})
add_dependencies(dodgebench_python dodgebench_python_files)
# LibTorch's module (training/CMakeLists.txt): the extension opens it for TorchScript policies,
# from build/lib/dodgebench/ in the build tree and from the package's folder once installed.
add_dependencies(dodgebench_python dodgebench_torch)

execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib', vars={'platbase': '.', 'base': '.'}))"
                OUTPUT_VARIABLE DODGE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS dodgebench_python dodgebench_torch
        LIBRARY DESTINATION ${DODGE_PYTHON_SITE}/dodgebench)
install(FILES ${python_sources} DESTINATION ${DODGE_PYTHON_SITE}/dodgebench)
# The module runs plug-in policies out of process through dodgebench-plugin-worker, which it
# looks for beside itself (policies/src/plugin.cc).
install(TARGETS dodgebench-plugin-worker RUNTIME DESTINATION ${DODGE_PYTHON_SITE}/dodgebench)
