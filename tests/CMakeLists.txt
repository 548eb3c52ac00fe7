find_package(GTest REQUIRED)
# The decoders the render and CLI tests read files with (support/image_files.hpp): libwebp's
# (WebPDecodeRGBA, WebPAnimDecoder) and zlib's (the report's gzipped CSV files).
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBPDEMUX REQUIRED IMPORTED_TARGET libwebpdemux libwebp)
find_package(ZLIB REQUIRED)
include(GoogleTest)
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(ragdoll)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(bench)
