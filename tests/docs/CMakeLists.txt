# Checks that keep the documentation true: links resolve, commands shown parse, the reference
# pages match the tool's --help, the guide's example scripts run.
include(${CMAKE_CURRENT_SOURCE_DIR}/docs_check.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/guide_examples.cmake OPTIONAL)
