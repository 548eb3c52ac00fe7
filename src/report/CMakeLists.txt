# The report layer: runs scenarios, checks, the Box2D comparison and the renderer, and writes
# the self-contained HTML report with summary.json, junit.xml, CSV, frames and plots.
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)

# The version and commit for the report's header (BIPED9_GIT_COMMIT from the top CMakeLists).
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/report/version.hpp @ONLY)

add_library(biped9_report STATIC
  check_format.cpp identities.cpp box2d.cpp figures.cpp png_read.cpp image_diff.cpp
  baseline.cpp outputs.cpp page.cpp page_assets.cpp gzip.cpp report.cpp scenario_about.cpp)
# report/version.hpp is public: the sweep's outputs carry the same version and commit.
target_include_directories(biped9_report PUBLIC ${PROJECT_SOURCE_DIR}/src
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(biped9_report PUBLIC biped9_sim biped9_ragdoll biped9_render
                      PRIVATE PNG::PNG ZLIB::ZLIB PkgConfig::WEBP Threads::Threads biped9_warnings)
