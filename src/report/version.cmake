# Writes report/version.hpp (kVersion, kGitCommit) at every build: the version of CMake's
# project(), the commit HEAD of the source tree when it is the top of a git work tree ("unknown"
# otherwise: a tarball, or a tree extracted inside another repository). The header is rewritten
# only when its text changes, so that a build without a new commit compiles nothing again.
# cmake -DSOURCE_DIR=... -DTEMPLATE=version.hpp.in -DOUT=.../version.hpp -DBIPED9_VERSION=X -P
set(BIPED9_GIT_COMMIT unknown)
execute_process(COMMAND git rev-parse --show-toplevel WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
if(status EQUAL 0)
  file(REAL_PATH "${top}" top)
  file(REAL_PATH "${SOURCE_DIR}" source)
  if(top STREQUAL source)
    execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                    OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                    RESULT_VARIABLE status)
    if(status EQUAL 0 AND commit MATCHES "^[0-9a-f]+$")
      set(BIPED9_GIT_COMMIT ${commit})
    endif()
  endif()
endif()
configure_file(${TEMPLATE} ${OUT}.new @ONLY)
file(COPY_FILE ${OUT}.new ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.new)
