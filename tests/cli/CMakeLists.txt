find_package(PNG REQUIRED)
add_executable(biped9_cli_tests test_cmd_model.cpp test_cmd_simulate.cpp test_cmd_compare.cpp test_cmd_render.cpp
                                test_reproducible.cpp test_cmd_report.cpp test_bad_input.cpp
                                test_help.cpp test_cmd_sweep.cpp test_outputs.cpp
                                test_gait_contradictions.cpp)
target_include_directories(biped9_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# junit.xml is validated with xmllint against this schema when it is given (the tests are
# skipped otherwise): junit-10.xsd of Jenkins' xUnit plugin, github.com/jenkinsci/xunit-plugin,
# src/main/resources/org/jenkinsci/plugins/xunit/types/model/xsd/junit-10.xsd.
set(BIPED9_JUNIT_XSD "" CACHE FILEPATH "junit-10.xsd of Jenkins' xUnit plugin (junit.xml tests)")
# The default OpenGL backend as its error messages name it.
list(GET BIPED9_GL_BACKENDS 0 default_gl)
set(default_gl_label OSMesa)
if(default_gl STREQUAL egl)
  set(default_gl_label EGL)
endif()
target_compile_definitions(biped9_cli_tests PRIVATE BIPED9_EXE="$<TARGET_FILE:biped9>"
                           BIPED9_GL_DEFAULT_LABEL="${default_gl_label}"
                           BIPED9_ASSETS="${BIPED9_ASSETS_DIR}"
                           BIPED9_JUNIT_XSD="${BIPED9_JUNIT_XSD}")
target_link_libraries(biped9_cli_tests PRIVATE biped9_model biped9_sim
                      nlohmann_json::nlohmann_json PNG::PNG PkgConfig::WEBPDEMUX ZLIB::ZLIB
                      GTest::gtest_main biped9_warnings)
add_dependencies(biped9_cli_tests biped9)
# The commands that draw (render, plot, report) under each OpenGL backend. Sanitized builds run
# only render and plot again (the backends' own code); the reports under the second backend,
# which repeat the same code with the same pixels, run in release builds.
if(BIPED9_SANITIZE)
  biped9_add_test_suites_per_backend(biped9_cli_tests "CmdRender*:ReproducibleRender*")
  set(report_backends "")
else()
  biped9_add_test_suites_per_backend(biped9_cli_tests "CmdRender*:CmdReport*:ReproducibleRender*")
  set(report_backends ${BIPED9_GL_OTHER_BACKENDS})
endif()

# The default report, written once (every built-in scenario, small frames) by the fixture
# report_default, read by biped9_report_default_tests: summary/JUnit agreement, links, and
# the page in headless Chromium (a screenshot lands next to the report, in Testing/).
set(default_report ${CMAKE_BINARY_DIR}/Testing/report-default)
set(default_report_size --width 320 --height 180 --fps 10)
add_test(NAME report_default COMMAND biped9 report --out ${default_report} ${default_report_size})
set_tests_properties(report_default PROPERTIES FIXTURES_SETUP report_default TIMEOUT 900 COST 500)
# The same report under each other OpenGL backend: the same bytes (frames, animations, plots,
# CSV, JSON), but for the pages that carry the time of writing.
foreach(backend IN LISTS report_backends)
  add_test(NAME report_default.${backend}
           COMMAND biped9 report --out ${default_report}-${backend} ${default_report_size})
  set_tests_properties(report_default.${backend} PROPERTIES ENVIRONMENT BIPED9_GL=${backend}
                       FIXTURES_SETUP report_default_${backend} TIMEOUT 900 COST 500)
  add_test(NAME report_default_same_bytes.${backend}
           COMMAND diff -r -x index.html -x summary.json -x summary.md ${default_report}
                   ${default_report}-${backend})
  set_tests_properties(report_default_same_bytes.${backend} PROPERTIES
                       FIXTURES_REQUIRED "report_default;report_default_${backend}")
endforeach()
add_executable(biped9_report_default_tests test_report_default.cpp)
target_include_directories(biped9_report_default_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(biped9_report_default_tests
                           PRIVATE BIPED9_DEFAULT_REPORT="${default_report}"
                                   BIPED9_EXE="$<TARGET_FILE:biped9>"
                                   BIPED9_JUNIT_XSD="${BIPED9_JUNIT_XSD}")
target_link_libraries(biped9_report_default_tests PRIVATE biped9_sim nlohmann_json::nlohmann_json
                      PNG::PNG PkgConfig::WEBPDEMUX ZLIB::ZLIB GTest::gtest_main biped9_warnings)
# Sanitized builds leave out the page in headless Chromium: none of biped9's code runs in it,
# and release builds open the same page (its bytes differ only in the time of writing).
set(default_report_filter "*")
if(BIPED9_SANITIZE)
  set(default_report_filter "-DefaultReport.OpensInABrowser*")
endif()
biped9_add_test_suites(biped9_report_default_tests FILTER "${default_report_filter}"
                       PROPERTIES FIXTURES_REQUIRED report_default)

# Sweeps on a real scheduler: GNU parallel running shards, then merge and a byte comparison
# (skipped without GNU parallel).
add_test(NAME sweep_gnu_parallel
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/schedulers/gnu_parallel.sh $<TARGET_FILE:biped9>
                 ${PROJECT_SOURCE_DIR}/tests/schedulers/steps.json)
set_tests_properties(sweep_gnu_parallel PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# And as a Slurm job array on a single-node cluster the script starts and stops itself (skipped,
# naming why, when not root or without Debian's slurmctld, slurmd and munge).
add_test(NAME sweep_slurm
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/schedulers/slurm.sh $<TARGET_FILE:biped9>
                 ${PROJECT_SOURCE_DIR}/tests/schedulers/steps.json)
set_tests_properties(sweep_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# biped9 --version against the source tree's commit; a tree outside git gives "unknown".
add_test(NAME version COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/version.sh $<TARGET_FILE:biped9>
                              ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION}
                              ${CMAKE_BINARY_DIR}/src/report/generated/report/version.hpp)
