find_package(GTest REQUIRED)
# The decoders the render and CLI tests read files with (support/image_files.hpp): libwebp's
# (WebPDecodeRGBA, WebPAnimDecoder) and zlib's (the report's gzipped CSV files).
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBPDEMUX REQUIRED IMPORTED_TARGET libwebpdemux libwebp)
find_package(ZLIB REQUIRED)
include(GoogleTest)

# The built-in OpenGL backends but the default, that the tests run under a second time.
set(BIPED9_GL_OTHER_BACKENDS ${BIPED9_GL_BACKENDS})
list(REMOVE_AT BIPED9_GL_OTHER_BACKENDS 0)

# The test cases of TARGET, once as they are (the default backend), and those that match the
# gtest filter (default: all) once more per other built-in OpenGL backend, with BIPED9_GL set
# and the backend's name as suffix (".egl").
function(biped9_discover_tests_per_backend target)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
  set(filter "*")
  if(ARGC GREATER 1)
    set(filter ${ARGV1})
  endif()
  foreach(backend IN LISTS BIPED9_GL_OTHER_BACKENDS)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES TEST_SUFFIX .${backend}
                         TEST_FILTER ${filter} PROPERTIES ENVIRONMENT BIPED9_GL=${backend})
  endforeach()
endfunction()
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(ragdoll)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(sweep)
add_subdirectory(cli)
if(BIPED9_BUILD_BENCH)
  add_subdirectory(bench)
endif()
