# The report layer: runs scenarios, checks, the Box2D comparison, the MuJoCo check and the
# renderer, and writes the self-contained HTML report with summary.json, junit.xml, CSV, frames
# and plots.
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # the CSV files' gzip

# The version and commit (report/version.hpp, for the report's header, the sweep's outputs and
# biped9 --version), written at every build by version.cmake, so that the commit is the one built.
set(version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/report/version.hpp)
add_custom_target(biped9_version
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in -DOUT=${version_header}
                          -DBIPED9_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
                  BYPRODUCTS ${version_header} COMMENT "" VERBATIM)

add_library(biped9_report STATIC
  check_format.cpp identities.cpp box2d.cpp figures.cpp png_read.cpp image_diff.cpp
  baseline.cpp outputs.cpp page.cpp page_assets.cpp gzip.cpp report.cpp scenario_about.cpp mujoco.cpp)
# report/version.hpp is public: the sweep's outputs carry the same version and commit.
target_include_directories(biped9_report PUBLIC ${PROJECT_SOURCE_DIR}/src
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(biped9_report biped9_version)
target_link_libraries(biped9_report PUBLIC biped9_sim biped9_ragdoll biped9_mujoco_engine biped9_render
                      PRIVATE PNG::PNG PkgConfig::DEFLATE PkgConfig::WEBP Threads::Threads biped9_warnings)
