# The render layer: headless OpenGL through OSMesa, text through FreeType, PNG through libpng,
# WebP stills through libwebp and animated WebP through its WebPAnimEncoder (libwebpmux).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(WEBPMUX REQUIRED IMPORTED_TARGET libwebpmux)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)

# The GLSL sources of shaders/, embedded into a generated header.
set(shader_sources ${PROJECT_SOURCE_DIR}/shaders/painter.vert
                   ${PROJECT_SOURCE_DIR}/shaders/painter.frag)
set(shader_header ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shader_sources.hpp)
list(JOIN shader_sources "," shader_list)
add_custom_command(
  OUTPUT ${shader_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${shader_header} -DINPUTS=${shader_list}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding the GLSL sources of shaders/" VERBATIM)

add_library(biped9_render STATIC
  gl_context.cpp renderer.cpp painter.cpp font.cpp png.cpp ticks.cpp trajectory.cpp figure.cpp
  animation.cpp webp.cpp plot.cpp columns.cpp ${shader_header})
target_include_directories(biped9_render PUBLIC ${PROJECT_SOURCE_DIR}/src
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(biped9_render PUBLIC biped9_sim biped9_model
                      PRIVATE PkgConfig::OSMESA PkgConfig::WEBPMUX PNG::PNG Freetype::Freetype Threads::Threads
                              biped9_warnings)
