# The documentation checks (tests/docs/check_docs.py, standard-library Python):
#   Docs.Links                  relative links, images and #anchors in README.md and docs/**/*.md
#   Docs.Commands               every `dodgebench ...` command in a code block parses
#   Docs.ReadmeBudget           README.md is a landing page: at most 250 lines
#   Docs.ReferenceMatchesHelp   docs/reference/ has a page per subcommand whose help blocks equal
#                               the tool's --help (docs/reference/make.sh rewrites them)
#   Docs.CheckSelfTest          each check reports a fault planted in a scratch tree
# Debian's python3 first (the one setup.sh installs), else whichever CMake finds.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "No python3: the documentation checks (Docs.*) are not registered")
  return()
endif()

set(DODGE_DOCS_CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py
    --root ${PROJECT_SOURCE_DIR})
add_test(NAME Docs.Links COMMAND ${DODGE_DOCS_CHECK} links)
add_test(NAME Docs.Commands
         COMMAND ${DODGE_DOCS_CHECK} --tool $<TARGET_FILE:dodgebench> commands)
add_test(NAME Docs.ReadmeBudget COMMAND ${DODGE_DOCS_CHECK} --max-readme-lines 250 readme-budget)
add_test(NAME Docs.ReferenceMatchesHelp
         COMMAND ${DODGE_DOCS_CHECK} --tool $<TARGET_FILE:dodgebench> reference)
add_test(NAME Docs.CheckSelfTest
         COMMAND ${DODGE_DOCS_CHECK} --tool $<TARGET_FILE:dodgebench> selftest)
set_tests_properties(Docs.Links Docs.Commands Docs.ReadmeBudget Docs.ReferenceMatchesHelp
                     Docs.CheckSelfTest PROPERTIES LABELS docs TIMEOUT 120)
