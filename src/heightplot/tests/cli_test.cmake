# CLI test of heightplot, run by ctest as
#   cmake -DEXE=<heightplot> -DPROBE=<heightplot-png-probe> -DWORK=<scratch dir> -P cli_test.cmake
# Checks: the default and a --size render give a PNG of the right size holding the Figure 2.1
# picture, the temporary file is gone; bad options exit 2, an unwritable destination exits 1, and
# neither leaves any file behind.
foreach(var EXE PROBE WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "cli_test.cmake: -D${var}=... is required")
  endif()
endforeach()

set(failures 0)
macro(fail message)
  message(SEND_ERROR "FAIL: ${message}")
  math(EXPR failures "${failures} + 1")
endmacro()

function(fresh_dir)
  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${WORK}")
endfunction()

# Runs EXE with the given arguments; sets rc, out, err in the caller.
function(run_exe)
  execute_process(COMMAND "${EXE}" ${ARGN} RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(rc "${r}" PARENT_SCOPE)
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()

function(dir_listing result)
  file(GLOB entries LIST_DIRECTORIES true RELATIVE "${WORK}" "${WORK}/*" "${WORK}/.*")
  list(REMOVE_ITEM entries "." "..")
  set(${result} "${entries}" PARENT_SCOPE)
endfunction()

# 1. Default size, and the picture itself.
fresh_dir()
run_exe(-o "${WORK}/plot.png")
if(NOT (rc EQUAL 0))
  fail("default render exited ${rc}: ${err}")
endif()
execute_process(COMMAND "${PROBE}" "${WORK}/plot.png" 640 480 --figure-2.1 RESULT_VARIABLE probe_rc
                OUTPUT_VARIABLE probe_out ERROR_VARIABLE probe_err)
if(NOT (probe_rc EQUAL 0))
  fail("default render: ${probe_err}")
endif()
message(STATUS "${probe_out}")
dir_listing(listing)
if(NOT ("${listing}" STREQUAL "plot.png"))
  fail("after a render the folder holds exactly plot.png, found: ${listing}")
endif()

# 2. --size, replacing an existing file.
run_exe(--size 320x200 -o "${WORK}/plot.png")
if(NOT (rc EQUAL 0))
  fail("--size 320x200 exited ${rc}: ${err}")
endif()
execute_process(COMMAND "${PROBE}" "${WORK}/plot.png" 320 200 --figure-2.1 RESULT_VARIABLE probe_rc
                ERROR_VARIABLE probe_err)
if(NOT (probe_rc EQUAL 0))
  fail("--size 320x200: ${probe_err}")
endif()
dir_listing(listing)
if(NOT ("${listing}" STREQUAL "plot.png"))
  fail("after a re-render the folder holds exactly plot.png, found: ${listing}")
endif()

# 2b. A usage error leaves an existing destination untouched.
file(SHA256 "${WORK}/plot.png" before)
run_exe(--size 0x0 -o "${WORK}/plot.png")
file(SHA256 "${WORK}/plot.png" after)
if(NOT (rc EQUAL 2 AND before STREQUAL after))
  fail("a usage error (exit ${rc}) changed the existing output file")
endif()

# 3. Usage errors: exit 2, a message on stderr naming the problem, no file.
# Each case: arguments (space-separated, @OUT@ = the output file) | text the message must contain.
set(bad_cases
  "--size 0x200 -o @OUT@|--size"
  "--size 640 -o @OUT@|--size"
  "--size 16385x10 -o @OUT@|--size"
  "--size 64x-4 -o @OUT@|--size"
  "--size axb -o @OUT@|--size"
  "--size 64x64x2 -o @OUT@|--size"
  "--bogus -o @OUT@|--bogus"
  "--size 64x64|--output"
  "-o @OUT@ extra|extra")
foreach(case IN LISTS bad_cases)
  string(FIND "${case}" "|" bar)
  string(SUBSTRING "${case}" 0 ${bar} arg_text)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${case}" ${bar} -1 expect_in_message)
  string(REPLACE "@OUT@" "${WORK}/bad.png" arg_text "${arg_text}")
  separate_arguments(args UNIX_COMMAND "${arg_text}")
  fresh_dir()
  run_exe(${args})
  if(NOT (rc EQUAL 2))
    fail("'${args}' exited ${rc}, expected 2")
  endif()
  string(FIND "${err}" "${expect_in_message}" found)
  if(found EQUAL -1)
    fail("'${args}': the message does not mention '${expect_in_message}': ${err}")
  endif()
  dir_listing(listing)
  if(NOT ("${listing}" STREQUAL ""))
    fail("'${args}' left files behind: ${listing}")
  endif()
endforeach()

# 4. Runtime error: the destination folder does not exist. Exit 1, message names the file, no file.
fresh_dir()
run_exe(-o "${WORK}/missing/plot.png")
if(NOT (rc EQUAL 1))
  fail("writing into a missing folder exited ${rc}, expected 1")
endif()
string(FIND "${err}" "missing/plot.png" found)
if(found EQUAL -1)
  fail("the message does not name the file: ${err}")
endif()
dir_listing(listing)
if(NOT ("${listing}" STREQUAL ""))
  fail("a failed write left files behind: ${listing}")
endif()

# 5. --help: exit 0, usage on stdout, no file.
run_exe(--help)
if(NOT (rc EQUAL 0))
  fail("--help exited ${rc}")
endif()
string(FIND "${out}" "--size" found)
if(found EQUAL -1)
  fail("--help does not describe --size")
endif()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} check(s) failed")
endif()
file(REMOVE_RECURSE "${WORK}")
