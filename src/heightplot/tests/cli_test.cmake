# CLI test of heightplot, run by ctest as
#   cmake -DEXE=<heightplot> -DPROBE=<heightplot-png-probe> -DWORK=<scratch dir> -P cli_test.cmake
# Checks: an unlit render and a --size render give a PNG of the right size holding the Figure 2.1
# picture, the temporary file is gone; --figure, --figures, --frames/--frame-range write exactly the
# files they should; bad options and bad expressions exit 2, an unwritable destination and bad data
# files exit 1 with file:line:column messages, and none of them leaves any file behind.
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
run_exe(--no-lighting --grid -o "${WORK}/plot.png")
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
run_exe(--no-lighting --grid --size 320x200 -o "${WORK}/plot.png")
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

# 6. --figure and --figures: the right files, nothing else.
fresh_dir()
run_exe(--figure 2.11 -o "${WORK}/f.png")
execute_process(COMMAND "${PROBE}" "${WORK}/f.png" 640 320 RESULT_VARIABLE probe_rc ERROR_VARIABLE probe_err)
if(NOT (rc EQUAL 0 AND probe_rc EQUAL 0))
  fail("--figure 2.11 (exit ${rc}): ${err} ${probe_err}")
endif()
fresh_dir()
run_exe(--figures "${WORK}/all" --size 160x120)
file(GLOB figures RELATIVE "${WORK}/all" "${WORK}/all/*" "${WORK}/all/.*")
list(SORT figures)
set(expected figure-2.1.png figure-2.11.png figure-2.2.png figure-2.3a.png figure-2.3b.png figure-2.5.png figure-2.6.png
    figure-2.7a.png figure-2.7b.png figure-2.7c.png figure-2.8.png)
if(NOT (rc EQUAL 0 AND "${figures}" STREQUAL "${expected}"))
  fail("--figures DIR (exit ${rc}) wrote: ${figures}; ${err}")
endif()
# --size given to --figures overrides every figure's, including 2.11's own.
execute_process(COMMAND "${PROBE}" "${WORK}/all/figure-2.11.png" 160 120 RESULT_VARIABLE probe_rc ERROR_VARIABLE probe_err)
if(NOT (probe_rc EQUAL 0))
  fail("--figures --size 160x120: ${probe_err}")
endif()

# 7. Batch: --frames / --frame-range write exactly their numbered frames.
fresh_dir()
run_exe(--frames 4 --orbit 90 --size 64x48 --jobs 2 -o "${WORK}/anim.png")
dir_listing(listing)
if(NOT (rc EQUAL 0 AND "${listing}" STREQUAL "anim-0000.png;anim-0001.png;anim-0002.png;anim-0003.png"))
  fail("--frames 4 (exit ${rc}) wrote: ${listing}; ${err}")
endif()
file(SHA256 "${WORK}/anim-0000.png" f0)
file(SHA256 "${WORK}/anim-0001.png" f1)
if(f0 STREQUAL f1)
  fail("--orbit: frames 0 and 1 are identical")
endif()
fresh_dir()
run_exe(--frames 10 --frame-range 3:5 --size 64x48 -o "${WORK}/anim.png")
dir_listing(listing)
if(NOT (rc EQUAL 0 AND "${listing}" STREQUAL "anim-0003.png;anim-0004.png"))
  fail("--frame-range 3:5 (exit ${rc}) wrote: ${listing}; ${err}")
endif()
# The same frame rendered as part of a shard and of the whole run is the same image.
run_exe(--frames 10 --size 64x48 --jobs 1 -o "${WORK}/whole.png")
file(SHA256 "${WORK}/anim-0004.png" shard)
file(SHA256 "${WORK}/whole-0004.png" whole)
if(NOT (shard STREQUAL whole))
  fail("frame 4 differs between --frame-range 3:5 and the whole run")
endif()

# 8. Data files and expressions. Each case: file content (or - for none) | arguments | exit code |
# text the message must contain. @IN@ is the data file, @OUT@ the output.
set(data_cases
  "1,2,3\n4,5,6\n7,8\n|--data @IN@ -o @OUT@|1|in.txt:3:4: ragged row"
  "1,2\n3,x\n|--data @IN@ -o @OUT@|1|in.txt:2:3: expected a number, found 'x'"
  "1,2\n3,nan\n|--data @IN@ --nan error -o @OUT@|1|in.txt:2:3: NaN cell"
  "P5 100000 100000 255\n|--data @IN@ -o @OUT@|1|too large"
  "-|--data @IN@ -o @OUT@|1|in.txt: cannot open"
  "-|--function sin(x -o @OUT@|2|bad expression 'sin(x'"
  "-|--function x+q -o @OUT@|2|found at position 2"
  "-|--figure 9.9 -o @OUT@|2|unknown figure '9.9'"
  "-|--texture @IN@ -o @OUT@|1|in.txt: cannot open")
foreach(case IN LISTS data_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 content)
  list(GET parts 1 arg_text)
  list(GET parts 2 want_rc)
  list(GET parts 3 want_text)
  fresh_dir()
  if(NOT content STREQUAL "-")
    string(REPLACE "\\n" "\n" content "${content}")
    file(WRITE "${WORK}/in.txt" "${content}")
  endif()
  string(REPLACE "@IN@" "${WORK}/in.txt" arg_text "${arg_text}")
  string(REPLACE "@OUT@" "${WORK}/out.png" arg_text "${arg_text}")
  separate_arguments(args UNIX_COMMAND "${arg_text}")
  run_exe(${args})
  if(NOT (rc EQUAL want_rc))
    fail("'${arg_text}' exited ${rc}, expected ${want_rc}: ${err}")
  endif()
  string(FIND "${err}" "${want_text}" found)
  if(found EQUAL -1)
    fail("'${arg_text}': the message does not contain '${want_text}': ${err}")
  endif()
  if(EXISTS "${WORK}/out.png")
    fail("'${arg_text}' left an output file")
  endif()
  file(REMOVE "${WORK}/in.txt")
  dir_listing(listing)
  if(NOT ("${listing}" STREQUAL ""))
    fail("'${arg_text}' left files behind: ${listing}")
  endif()
endforeach()

# 9. A good CSV renders; a later bad one leaves the first output untouched.
fresh_dir()
file(WRITE "${WORK}/good.csv" "0,0.5,0\n0.5,1,0.5\n0,0.5,0\n")
run_exe(--data "${WORK}/good.csv" --shading gouraud --colormap viridis --size 80x60 -o "${WORK}/out.png")
if(NOT (rc EQUAL 0 AND EXISTS "${WORK}/out.png"))
  fail("rendering good.csv exited ${rc}: ${err}")
endif()
file(SHA256 "${WORK}/out.png" before)
file(WRITE "${WORK}/bad.csv" "0,1\n2\n")
run_exe(--data "${WORK}/bad.csv" -o "${WORK}/out.png")
file(SHA256 "${WORK}/out.png" after)
if(NOT (rc EQUAL 1 AND before STREQUAL after))
  fail("a bad data file (exit ${rc}) changed the existing output")
endif()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} check(s) failed")
endif()
file(REMOVE_RECURSE "${WORK}")
