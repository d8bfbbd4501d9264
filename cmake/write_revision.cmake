# Script mode (cmake -P), run at every build by the lubdyn_revision target: writes OUT from IN
# with LUBDYN_REVISION = the commit of SOURCE_DIR (`git describe --always --dirty --exclude=*`:
# the abbreviated hash, "-dirty" with uncommitted changes; tags are ignored so that the value
# stays a hash), or "unknown" when SOURCE_DIR is not the top of a git checkout (a tarball, or
# a copy inside another repository, whose commit it is not). configure_file rewrites OUT only
# when the revision changed, so an unchanged tree recompiles nothing.
set(LUBDYN_REVISION "unknown")
execute_process(
  COMMAND git -C "${SOURCE_DIR}" rev-parse --show-toplevel
  OUTPUT_VARIABLE top
  RESULT_VARIABLE git_status
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
file(REAL_PATH "${SOURCE_DIR}" source_real)
if(git_status EQUAL 0 AND NOT top STREQUAL "")
  file(REAL_PATH "${top}" top_real)
  if(top_real STREQUAL source_real)
    execute_process(
      COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12 --exclude=*
      OUTPUT_VARIABLE described
      RESULT_VARIABLE git_status
      OUTPUT_STRIP_TRAILING_WHITESPACE
      ERROR_QUIET)
    if(git_status EQUAL 0 AND NOT described STREQUAL "")
      set(LUBDYN_REVISION "${described}")
    endif()
  endif()
endif()
configure_file("${IN}" "${OUT}" @ONLY)
