# Docs.GuideExamples: the example policies of docs/guide/submitting.md run as the guide says.
# Both scripts in docs/guide/examples/ train and save their archives with /usr/bin/python3;
# `dodgebench policy-info` loads each; a short `dodgebench run` flies both on one scenario (the
# first of dodgedrone-easy) without a policy error; and an archive whose metadata declares the
# wrong observation is refused with the error the guide shows. Skipped (exit status 77) when
# /usr/bin/python3 cannot import torch (Debian's python3-torch; setup.sh installs it).
#
# Included by tests/docs/CMakeLists.txt, this file registers the test; run with `cmake -P`, it is
# the test.

if(NOT CMAKE_SCRIPT_MODE_FILE)
  add_test(NAME Docs.GuideExamples
    COMMAND /bin/sh -c [[
/usr/bin/python3 -c 'import torch' 2>/dev/null || {
  echo "Docs.GuideExamples skipped: /usr/bin/python3 cannot import torch"\
       "(install python3-torch, as setup.sh does)"
  exit 77
}
exec "$0" "-DDODGEBENCH=$1" "-DEXAMPLES=$2" "-DOUT=$3" -P "$4"
]]
            ${CMAKE_COMMAND} $<TARGET_FILE:dodgebench> ${PROJECT_SOURCE_DIR}/docs/guide/examples
            ${CMAKE_CURRENT_BINARY_DIR}/guide_examples ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(Docs.GuideExamples PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  return()
endif()

set(PYTHON /usr/bin/python3)

# Runs a command; fails the test with its output unless it exits 0. The output is in `out`.
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${ARGN}\n${o}${e}")
  endif()
  message(STATUS "${what}: ok\n${o}${e}")
  set(out "${o}${e}" PARENT_SCOPE)
endfunction()

function(expect text what)
  string(FIND "${out}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: expected '${text}' in:\n${out}")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

step("mlp_policy.py" ${PYTHON} ${EXAMPLES}/mlp_policy.py --out ${OUT}/mlp.pt)
step("lstm_policy.py" ${PYTHON} ${EXAMPLES}/lstm_policy.py --out ${OUT}/lstm.pt)

step("policy-info mlp.pt" ${DODGEBENCH} policy-info ${OUT}/mlp.pt)
expect("observation: student-v1, 75 values" "policy-info mlp.pt")
step("policy-info lstm.pt" ${DODGEBENCH} policy-info ${OUT}/lstm.pt)
expect("control: 50 Hz, recurrent" "policy-info lstm.pt")
expect("observation: custom, 19 values" "policy-info lstm.pt")

# One scenario: the first of dodgedrone-easy (benchmark/suites/dodgedrone-easy.yaml).
file(WRITE ${OUT}/one.yaml [[
format: dodgebench-suite/1
name: guide-check
version: 1
split: test
description: the first scenario of dodgedrone-easy
scenarios:
  - generate: {level: easy, environment: none, first_seed: 1000000, count: 1}
]])
step("run" ${DODGEBENCH} run --policy ${OUT}/mlp.pt --policy ${OUT}/lstm.pt
     --suite ${OUT}/one.yaml --threads 1 --out ${OUT}/run --quiet)
file(STRINGS ${OUT}/run/episodes.csv rows REGEX "^[^#]")
list(LENGTH rows n)
if(NOT n EQUAL 3)  # the header and one episode per policy
  message(FATAL_ERROR "run: expected 2 episodes in episodes.csv, found:\n${rows}")
endif()
foreach(row IN LISTS rows)
  if(row MATCHES ",(policy_error|diverged),")
    message(FATAL_ERROR "run: an episode ended in a policy error or diverged:\n${row}")
  endif()
endforeach()

# The loader's check: the same module declared with teacher-v1 (105 values) is refused.
step("redeclare" ${PYTHON} -c [[
import json, sys, torch
extra = {"dodgebench.json": ""}
module = torch.jit.load(sys.argv[1], _extra_files=extra)
meta = json.loads(extra["dodgebench.json"])
meta["observation"] = "teacher-v1"
torch.jit.save(module, sys.argv[2], _extra_files={"dodgebench.json": json.dumps(meta)})
]] ${OUT}/mlp.pt ${OUT}/wrong.pt)
execute_process(COMMAND ${DODGEBENCH} policy-info ${OUT}/wrong.pt
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
set(out "${o}${e}")
if(rc EQUAL 0)
  message(FATAL_ERROR "policy-info accepted an archive declaring the wrong observation:\n${out}")
endif()
expect("metadata: the policy declares obs_dim 75; its observation layout gives 105 values"
       "policy-info wrong.pt")
message(STATUS "the mismatched archive is refused:\n${out}")
