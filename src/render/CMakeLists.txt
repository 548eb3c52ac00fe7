# The render layer: headless OpenGL through OSMesa and/or EGL (surfaceless), text through
# FreeType, PNG through libpng, WebP stills through libwebp and animated WebP through its
# WebPAnimEncoder (libwebpmux).
find_package(PkgConfig REQUIRED)

# The OpenGL backends (gl_context.cpp): each one built in when found, at least one required.
option(BIPED9_WITH_OSMESA "Build the OSMesa backend when libosmesa6-dev is found" ON)
option(BIPED9_WITH_EGL "Build the EGL backend when libegl-dev is found" ON)
set(gl_backends "")
set(gl_libraries "")
foreach(backend osmesa egl)
  string(TOUPPER ${backend} name)
  set(have_${backend} 0)
  if(BIPED9_WITH_${name})
    pkg_check_modules(${name} IMPORTED_TARGET ${backend})
    if(${name}_FOUND)
      set(have_${backend} 1)
      list(APPEND gl_backends ${backend})
      list(APPEND gl_libraries PkgConfig::${name})
    endif()
  endif()
endforeach()
# libOSMesa is opened by gl_context.cpp when the first OSMesa context is made, not linked: it
# links LLVM, and loading that costs every process about 0.1 s of CPU at its start, rendering
# or not. Its headers are used as they are; the name it is opened by is its SONAME.
if(have_osmesa)
  find_library(BIPED9_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${BIPED9_OSMESA_LIBRARY} OUTPUT_VARIABLE dump
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0 OR NOT dump MATCHES "SONAME +([^ \n]+)")
    message(FATAL_ERROR "biped9: no SONAME in ${BIPED9_OSMESA_LIBRARY} (${CMAKE_OBJDUMP} -p)")
  endif()
  set(osmesa_soname ${CMAKE_MATCH_1})
  list(REMOVE_ITEM gl_libraries PkgConfig::OSMESA)
  list(APPEND gl_libraries ${CMAKE_DL_LIBS})
endif()
if(NOT gl_backends)
  message(FATAL_ERROR "biped9 needs an OpenGL backend: OSMesa (libosmesa6-dev) or EGL "
                      "(libegl-dev, libegl-mesa0, libgl1-mesa-dri); scripts/setup-deps.sh")
endif()
message(STATUS "biped9: OpenGL backends built in: ${gl_backends}")
set(BIPED9_GL_BACKENDS ${gl_backends} PARENT_SCOPE)  # the tests run under each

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
  animation.cpp webp.cpp plot.cpp torso_frames.cpp ${shader_header})
# Not in unity batches: gl_context.cpp's backend headers bring GL/gl.h (OpenGL 1.x), which
# clashes with the glcorearb.h of the other files (and the layer is light on templates).
set_target_properties(biped9_render PROPERTIES UNITY_BUILD OFF)
target_include_directories(biped9_render PUBLIC ${PROJECT_SOURCE_DIR}/src
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(biped9_render PUBLIC biped9_sim biped9_model
                      PRIVATE ${gl_libraries} PkgConfig::WEBPMUX PNG::PNG Freetype::Freetype Threads::Threads
                              biped9_warnings)
set_source_files_properties(gl_context.cpp PROPERTIES COMPILE_DEFINITIONS
                            "BIPED9_HAVE_OSMESA=${have_osmesa};BIPED9_HAVE_EGL=${have_egl};BIPED9_OSMESA_SONAME=\"${osmesa_soname}\"")
if(have_osmesa)
  target_include_directories(biped9_render PRIVATE ${OSMESA_INCLUDE_DIRS})
endif()
