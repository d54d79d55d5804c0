# Runs `s2d feasibility` and checks what a user sees.
#   cmake -DS2D=<s2d binary> -DMODE=bad_input|json|grid -DWORK=<scratch folder> -P cli_check.cmake
cmake_minimum_required(VERSION 3.25)

set(PAPER --length 0.75 --width 0.35 --corridor 0.55 --push 0.10)

function(fail msg)
  message(FATAL_ERROR "feasibility CLI (${MODE}): ${msg}")
endfunction()

# run(<args...>): sets RC, OUT, ERR in the caller.
macro(run)
  execute_process(COMMAND ${S2D} feasibility ${ARGN} RESULT_VARIABLE RC OUTPUT_VARIABLE OUT ERROR_VARIABLE ERR)
endmacro()

function(expect_number json key lo hi)
  string(JSON v ERROR_VARIABLE err GET "${json}" ${key})
  if(err)
    fail("key ${key}: ${err}")
  endif()
  if(NOT v GREATER_EQUAL ${lo} OR NOT v LESS_EQUAL ${hi})
    fail("${key} = ${v}, expected within [${lo}, ${hi}]")
  endif()
endfunction()

function(expect_string json want)
  set(path ${ARGN})
  string(JSON v ERROR_VARIABLE err GET "${json}" ${path})
  if(err)
    fail("${path}: ${err}")
  endif()
  if(NOT v STREQUAL want)
    fail("${path} = '${v}', expected '${want}'")
  endif()
endfunction()

if(MODE STREQUAL "bad_input")
  set(cases
      "--length -0.75 --width 0.35 --corridor 0.55 --push 0.10"
      "--length 0 --width 0.35 --corridor 0.55 --push 0.10"
      "--length abc --width 0.35 --corridor 0.55 --push 0.10"
      "--length 0.75m --width 0.35 --corridor 0.55 --push 0.10"
      "--length nan --width 0.35 --corridor 0.55 --push 0.10"
      "--length inf --width 0.35 --corridor 0.55 --push 0.10"
      "--length 1e400 --width 0.35 --corridor 0.55 --push 0.10"
      "--length 11 --width 0.35 --corridor 0.55 --push 0.10"
      "--length 0.75 --width 0.80 --corridor 0.55 --push 0.10"
      "--length 0.75 --width -0.35 --corridor 0.55 --push 0.10"
      "--length 0.75 --width 0.35 --corridor 0 --push 0.10"
      "--length 0.75 --width 0.35 --corridor 25 --push 0.10"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0"
      "--length 0.75 --width 0.35 --corridor 0.55 --push -0.1"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 11"
      "--length 0.75 --width 0.35 --corridor 0.55"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --bogus"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --yaw-step 0"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --yaw-step 2"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid-length-steps 11"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid x.csv --grid-length-steps 1"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid x.csv --grid-corridor-steps 1000"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid x.csv --grid-corridor-steps 2.5"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid x.csv --grid-length-min 0.9 --grid-length-max 0.8"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid x.csv --grid-length-min 0.2"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid x.csv --grid-corridor-max -1"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid x.csv --grid-inplace maybe"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid /nonexistent-folder/x.csv"
      "--length 0.75 --width 0.35 --corridor 0.55 --push 0.10 --grid ${WORK}")
  foreach(c IN LISTS cases)
    separate_arguments(args UNIX_COMMAND "${c}")
    run(${args})
    if(NOT RC EQUAL 2)
      fail("'${c}' exited ${RC}, expected 2 (stderr: ${ERR})")
    endif()
    string(STRIP "${ERR}" e)
    string(FIND "${e}" "\n" nl)
    if(e STREQUAL "" OR NOT nl EQUAL -1)
      fail("'${c}' should print exactly one line on stderr, printed '${ERR}'")
    endif()
    if(NOT OUT STREQUAL "")
      fail("'${c}' printed to stdout: ${OUT}")
    endif()
    message(STATUS "ok (exit 2): ${c} -> ${e}")
  endforeach()
elseif(MODE STREQUAL "json")
  run(${PAPER} --json)
  if(NOT RC EQUAL 0)
    fail("exit ${RC}: ${ERR}")
  endif()
  string(JSON type ERROR_VARIABLE err TYPE "${OUT}")
  if(err OR NOT type STREQUAL "OBJECT")
    fail("stdout is not a JSON object: ${err}")
  endif()
  # The six required keys (hand-derived values in tests/feasibility/test_feasibility.cpp).
  expect_number("${OUT}" swept_diameter_m 0.8276 0.8277)
  expect_number("${OUT}" disc_bound_m 0.7064 0.7065)
  expect_number("${OUT}" inplace_exact_bound_m 0.5888 0.5889)
  expect_number("${OUT}" split_boundary_m 0.5639 0.5640)
  expect_number("${OUT}" residual_at_corridor_m 0.0139 0.0140)
  expect_number("${OUT}" any_motion_bound_m 0.5126 0.5127)
  expect_string("${OUT}" "rear-left corner" residual_location body_point)
  expect_string("${OUT}" "outer wall of leg 1" residual_location wall)
  expect_string("${OUT}" "first_yaw" residual_location phase)
  expect_number("${OUT}" "residual_location;turned_deg" 44.999 45.001)
  expect_number("${OUT}" "inscribed_disc;ratio_to_corridor" 1.1715 1.1716)
  message(STATUS "ok: JSON on the paper's values")
elseif(MODE STREQUAL "grid")
  set(csv ${WORK}/feasibility_grid_check.csv)
  file(REMOVE ${csv})
  run(${PAPER} --grid ${csv} --grid-length-steps 13 --grid-corridor-steps 13)
  if(NOT RC EQUAL 0)
    fail("exit ${RC}: ${ERR}")
  endif()
  file(STRINGS ${csv} lines)
  list(LENGTH lines n)
  if(NOT n EQUAL 170)
    fail("${csv} has ${n} lines, expected 1 + 13 x 13")
  endif()
  list(GET lines 0 header)
  if(NOT header STREQUAL "length_m,corridor_m,region")
    fail("header '${header}'")
  endif()
  foreach(row IN ITEMS "0.750000,0.550000,neither" "0.750000,0.600000,inplace_feasible" "1.000000,0.700000,split_only")
    list(FIND lines "${row}" at)
    if(at EQUAL -1)
      fail("row ${row} missing")
    endif()
  endforeach()
  # The paper's own criterion: in-place only above the disc bound (0.706 m at L = 0.75).
  run(${PAPER} --grid ${csv} --grid-length-steps 13 --grid-corridor-steps 13 --grid-inplace disc)
  file(STRINGS ${csv} lines)
  list(FIND lines "0.750000,0.600000,split_only" at)
  if(RC EQUAL 0 AND at EQUAL -1)
    fail("disc criterion: 0.75 x 0.60 should be split_only")
  endif()
  message(STATUS "ok: grid")
else()
  fail("unknown MODE")
endif()
