# Run at build time (POST_BUILD) by biped9_add_test_suites (tests/CMakeLists.txt): lists the
# gtest cases of EXECUTABLE that match FILTER and writes to CTEST_FILE one ctest test per suite,
# named after the suite plus SUFFIX, that runs those cases in one process. A suite whose every
# case skipped (GTEST_SKIP) is reported skipped; PROPERTIES (key;value;…) go to every test.
cmake_minimum_required(VERSION 3.25)

function(list_cases filter out_var)
  execute_process(COMMAND ${EXECUTABLE} --gtest_list_tests --gtest_filter=${filter}
                  OUTPUT_VARIABLE listing RESULT_VARIABLE status TIMEOUT 60)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${EXECUTABLE} --gtest_list_tests failed (${status}):\n${listing}")
  endif()
  # "Suite.\n  Case  # GetParam() = …\n": suite lines end in a dot, cases are indented.
  string(REPLACE ";" "\\;" listing "${listing}")
  string(REPLACE "\n" ";" lines "${listing}")
  set(cases "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE " *#.*" "" line "${line}")
    if(line MATCHES "^([^ ].*)\\.$")
      set(suite ${CMAKE_MATCH_1})
    elseif(line MATCHES "^  ([^ ]+)$")
      list(APPEND cases "${suite}.${CMAKE_MATCH_1}")
    endif()
  endforeach()
  set(${out_var} ${cases} PARENT_SCOPE)
endfunction()

list_cases("${FILTER}" selected)
list_cases("*" all)
set(suites ${selected})
list(TRANSFORM suites REPLACE "\\.[^.]*$" "")
list(REMOVE_DUPLICATES suites)

# Skipped: every case of the suite printed [  SKIPPED ] and nothing came after that list.
set(all_skipped "\\[  PASSED  \\] 0 tests\\.\n\\[  SKIPPED \\] [0-9]+ tests?, listed below:\n(\\[  SKIPPED \\] [^\n]*\n)*$")
set(properties "")
foreach(item IN LISTS PROPERTIES)
  string(APPEND properties " [==[${item}]==]")
endforeach()
set(script "")
foreach(suite IN LISTS suites)
  # The suite whole where the filter takes all of it, else its selected cases by name.
  set(in_suite ${selected})
  list(FILTER in_suite INCLUDE REGEX "^${suite}\\.[^.]*$")
  set(of_suite ${all})
  list(FILTER of_suite INCLUDE REGEX "^${suite}\\.[^.]*$")
  set(filter "${suite}.*")
  if(NOT in_suite STREQUAL of_suite)
    list(JOIN in_suite ":" filter)
  endif()
  string(APPEND script
         "add_test([==[${suite}${SUFFIX}]==] [==[${EXECUTABLE}]==] [==[--gtest_filter=${filter}]==])\n"
         "set_tests_properties([==[${suite}${SUFFIX}]==] PROPERTIES SKIP_REGULAR_EXPRESSION "
         "[==[${all_skipped}]==]${properties})\n")
endforeach()
file(WRITE ${CTEST_FILE} "${script}")
