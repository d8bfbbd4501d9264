# Script mode (cmake -P), run at every build by the lubdyn_revision target: writes OUT from IN
# with LUBDYN_REVISION = `git describe --always --dirty` of SOURCE_DIR, or "unknown" outside a
# git checkout. configure_file rewrites OUT only when the revision changed, so an unchanged
# tree recompiles nothing.
execute_process(
  COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE LUBDYN_REVISION
  RESULT_VARIABLE git_status
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(NOT git_status EQUAL 0 OR LUBDYN_REVISION STREQUAL "")
  set(LUBDYN_REVISION "unknown")
endif()
configure_file("${IN}" "${OUT}" @ONLY)
