# GLINT_GIT_COMMIT: the commit the sources were configured at (40 hex digits, "-dirty" appended
# when tracked files differed from it then), or "unknown" outside a git checkout. Images record
# it (io/provenance.h). CMake re-runs when HEAD or the branch it points at moves, so a new commit
# is picked up by the next build; edits to the working tree after configuring are not noticed.
set(GLINT_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse HEAD
                  OUTPUT_VARIABLE _glint_head OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _glint_rc ERROR_QUIET)
  if(_glint_rc EQUAL 0 AND _glint_head MATCHES "^[0-9a-f]+$")
    set(GLINT_GIT_COMMIT "${_glint_head}")
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} diff-index --quiet HEAD --
                    RESULT_VARIABLE _glint_dirty ERROR_QUIET)
    if(NOT _glint_dirty EQUAL 0)
      string(APPEND GLINT_GIT_COMMIT "-dirty")
    endif()
    # Re-configure when HEAD moves: HEAD itself (a branch switch) and the branch's ref file (a
    # commit), each only if it exists (a packed ref has no file; packed-refs covers it).
    foreach(_glint_ref HEAD packed-refs)
      execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --git-path ${_glint_ref}
                      OUTPUT_VARIABLE _glint_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      list(APPEND _glint_watch "${_glint_file}")
    endforeach()
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} symbolic-ref -q HEAD
                    OUTPUT_VARIABLE _glint_branch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_glint_branch)
      execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --git-path ${_glint_branch}
                      OUTPUT_VARIABLE _glint_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      list(APPEND _glint_watch "${_glint_file}")
    endif()
    foreach(_glint_file IN LISTS _glint_watch)
      if(NOT IS_ABSOLUTE "${_glint_file}")
        set(_glint_file "${PROJECT_SOURCE_DIR}/${_glint_file}")
      endif()
      if(EXISTS "${_glint_file}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_glint_file}")
      endif()
    endforeach()
  endif()
endif()
message(STATUS "glint commit: ${GLINT_GIT_COMMIT}")
