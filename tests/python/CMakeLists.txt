# The Python module's pytest suite (Debian's python3-pytest), one ctest test per file, against
# the module in build/python and the executable biped9. No cache or bytecode is written into the
# source tree.
foreach(suite robot simulate compare sweep render stubs)
  add_test(NAME python.${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;BIPED9_EXE=$<TARGET_FILE:biped9>;BIPED9_ASSETS=${BIPED9_ASSETS_DIR}")
endforeach()
