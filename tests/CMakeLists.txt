find_package(GTest REQUIRED)
# The decoders the render and CLI tests read files with (support/image_files.hpp): libwebp's
# (WebPDecodeRGBA, WebPAnimDecoder) and zlib's (the report's gzipped CSV files).
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBPDEMUX REQUIRED IMPORTED_TARGET libwebpdemux libwebp)
find_package(ZLIB REQUIRED)

# The built-in OpenGL backends but the default, that the tests run under a second time.
set(BIPED9_GL_OTHER_BACKENDS ${BIPED9_GL_BACKENDS})
list(REMOVE_AT BIPED9_GL_OTHER_BACKENDS 0)

# One ctest test per gtest suite of TARGET, its cases run in one process (a sanitized test binary
# takes longer to start than most cases take to run). FILTER (gtest syntax, default all) selects
# the cases, SUFFIX follows the suite's name, PROPERTIES (key value …) go to each test. The suites
# are listed when TARGET is built (tests/cmake/discover_suites.cmake), as gtest_discover_tests
# lists cases.
function(biped9_add_test_suites target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SUFFIX;FILTER" "PROPERTIES")
  if(NOT arg_FILTER)
    set(arg_FILTER "*")
  endif()
  set(ctest_file ${CMAKE_CURRENT_BINARY_DIR}/${target}${arg_SUFFIX}_suites.cmake)
  add_custom_command(
    TARGET ${target} POST_BUILD BYPRODUCTS ${ctest_file}
    COMMAND ${CMAKE_COMMAND} -D EXECUTABLE=$<TARGET_FILE:${target}> -D CTEST_FILE=${ctest_file}
            -D "FILTER=${arg_FILTER}" -D "SUFFIX=${arg_SUFFIX}" -D "PROPERTIES=${arg_PROPERTIES}"
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/cmake/discover_suites.cmake
    VERBATIM)
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${target}${arg_SUFFIX}_include.cmake)
  file(WRITE ${include_file}
       "if(EXISTS [==[${ctest_file}]==])\n  include([==[${ctest_file}]==])\nelse()\n"
       "  add_test([==[${target}${arg_SUFFIX}_NOT_BUILT]==] [==[${target}_NOT_BUILT]==])\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()

# The suites of TARGET once as they are (the default backend), and those whose cases match the
# gtest filter (default: all) once more per other built-in OpenGL backend, with BIPED9_GL set and
# the backend's name as suffix (".egl").
function(biped9_add_test_suites_per_backend target)
  set(filter "*")
  if(ARGC GREATER 1)
    set(filter ${ARGV1})
  endif()
  biped9_add_test_suites(${target})
  foreach(backend IN LISTS BIPED9_GL_OTHER_BACKENDS)
    biped9_add_test_suites(${target} SUFFIX .${backend} FILTER "${filter}"
                           PROPERTIES ENVIRONMENT BIPED9_GL=${backend})
  endforeach()
endfunction()
if(BIPED9_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The tests' own code runs for milliseconds: it is compiled for a short build, while the
# libraries under test and biped9_bench (above) keep the build type's flags. gcc's -O1 compiles
# the tests in a third less time than its -O3; under the sanitizers clang's -O1 takes as long as
# its -O2, so the sanitized build compiles them at -O0.
if(BIPED9_SANITIZE)
  set(tests_optimization -O0)
else()
  set(tests_optimization -O1)
endif()
set(BIPED9_TESTS_OPTIMIZATION ${tests_optimization} CACHE STRING
    "Optimization of the tests' own code (empty: the build type's)")
add_compile_options(${BIPED9_TESTS_OPTIMIZATION})
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(formats)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(ragdoll)
add_subdirectory(mujoco_engine)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(sweep)
add_subdirectory(cli)
if(BIPED9_WITH_PYTHON)
  add_subdirectory(python)
endif()
