# Fails unless every Catch2 test case is exactly one ctest entry.
#
# Catch2 2.13's catch_discover_tests splits a test name at each ';' (CMake's list
# separator): the halves become ctest entries whose filters match no test case, and the
# case itself never runs. This check lists each binary's cases (--list-test-names-only),
# reads ctest's entries (--show-only=json-v1) and fails when a case has no entry of its
# exact name, or a binary has more entries than cases: so every entry's filter is one
# test case's name. (A case with no assertion fails on its own: the entries run with
# --warn NoAssertions, tests/CMakeLists.txt.)
#
# -DCTEST=<ctest> -DBUILD=<top build folder> -DBINARIES=<test binary>|<test binary>...
set(failures "")

execute_process(COMMAND ${CTEST} --show-only=json-v1 WORKING_DIRECTORY ${BUILD}
                OUTPUT_VARIABLE json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctest --show-only=json-v1 failed (${rc})")
endif()

# CMake lists cannot hold ';' and mis-split at unbalanced brackets: mask both.
function(mask text out)
  string(REPLACE ";" "<semicolon>" text "${text}")
  string(REPLACE "[" "<open>" text "${text}")
  string(REPLACE "]" "<close>" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
function(unmask text out)
  string(REPLACE "<semicolon>" ";" text "${text}")
  string(REPLACE "<open>" "[" text "${text}")
  string(REPLACE "<close>" "]" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Each entry's binary and test-case filter (catch_discover_tests escapes , [ ] with '\').
string(JSON entries LENGTH "${json}" tests)
math(EXPR last "${entries} - 1")
foreach(i RANGE ${last})
  string(JSON argc LENGTH "${json}" tests ${i} command)
  if(argc LESS 2)
    continue()
  endif()
  string(JSON binary GET "${json}" tests ${i} command 0)
  string(JSON filter GET "${json}" tests ${i} command 1)
  foreach(char , [ ])
    string(REPLACE "\\${char}" "${char}" filter "${filter}")
  endforeach()
  mask("${filter}" filter)
  string(MAKE_C_IDENTIFIER "${binary}" key)
  string(APPEND filters_${key} "\n${filter}\n")
  math(EXPR count_${key} "${count_${key}} + 1")
endforeach()

string(REPLACE "|" ";" binaries "${BINARIES}")
set(total_cases 0)
foreach(binary IN LISTS binaries)
  string(MAKE_C_IDENTIFIER "${binary}" key)
  execute_process(COMMAND ${binary} --list-test-names-only OUTPUT_VARIABLE listed)
  mask("${listed}" listed)
  string(REPLACE "\n" ";" listed "${listed}")
  set(cases 0)
  foreach(case IN LISTS listed)
    if(case STREQUAL "")
      continue()
    endif()
    math(EXPR cases "${cases} + 1")
    unmask("${case}" shown)
    string(FIND "${filters_${key}}" "\n${case}\n" at)
    if(at EQUAL -1)
      string(APPEND failures "\n  '${shown}': no ctest entry runs this test case")
    endif()
    if(case MATCHES "<semicolon>")
      string(APPEND failures "\n  '${shown}': a ';' in a test name splits it into entries that run nothing")
    endif()
  endforeach()
  if(NOT "${count_${key}}" EQUAL cases)
    string(APPEND failures "\n  ${binary}: ${cases} test cases but ${count_${key}} ctest entries")
  endif()
  math(EXPR total_cases "${total_cases} + ${cases}")
endforeach()

if(failures)
  message(FATAL_ERROR "test cases and ctest entries differ:${failures}")
endif()
message(STATUS "${total_cases} test cases, one ctest entry each")
