# The input/output layer below sim, used by every layer: the input error, validated JSON fields,
# CSV files (read gzipped or not), files written under a temporary name and renamed, and output
# folders replaced whole.
find_package(ZLIB REQUIRED)  # CSV files read gzipped or not
add_library(biped9_io STATIC json_fields.cpp csv.cpp part_file.cpp output_folder.cpp)
biped9_fuzz_coverage(biped9_io)
target_include_directories(biped9_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_io PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE ZLIB::ZLIB biped9_warnings)
