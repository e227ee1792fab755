# catenaria-cli study on the two-pantograph sign-off line (issue 22): a speed sweep 280, 440 km/h
# whose second value is at the contact wire's wave speed (438 km/h), so that run is refused.
#  - exit 1, the summary and study.json say "1 of 2 runs done, 1 failed" with the run and its
#    reason, study.csv marks it failed with its reason;
#  - --allow-failures: exit 0, the same account;
#  - `study --json` gives the statistics of both pantographs and names the governing one (the
#    verdict's rule: most failed checks, then the largest ratio to a limit), checked here from
#    the numbers.
include(${CMAKE_CURRENT_LIST_DIR}/study_support.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

file(WRITE ${WORK_DIR}/wave.json "{
  \"format\": \"catenaria-study\", \"format_version\": 1, \"name\": \"wave\",
  \"base_case\": \"${SIGNOFF_CASE}\",
  \"set\": {\"solver.max_element_length_m\": 1.0, \"solver.time_step_s\": 0.001},
  \"parameters\": [{\"path\": \"operation.speed_kmh\", \"values\": [280, 440]}]
}
")
run_cli(1 out study ${WORK_DIR}/wave.json --out ${WORK_DIR}/wave --jobs 1)
foreach(expected "Study wave: 1 of 2 runs done, 1 failed"
                 "failed: run 1: the run at operation.speed_kmh = 440: "
                 "wave speed"
                 "governing pantograph: [12] \\("
                 "operation.speed_kmh = 280, pantograph 1: mean_N"
                 "operation.speed_kmh = 280, pantograph 2: mean_N"
                 "operation.speed_kmh = 440, pantograph 1: no run done"
                 "1 run\\(s\\) failed; their statistics are missing \\(exit 1")
  if(NOT out MATCHES "${expected}")
    message(FATAL_ERROR "study with a refused run: \"${expected}\" not in\n${out}")
  endif()
endforeach()
file(READ ${WORK_DIR}/wave/study.csv csv)
if(NOT csv MATCHES "^run,point,sample,operation.speed_kmh,status,p1_mean_N,[^\n]*,p2_mean_N,[^\n]*,reason,solver_s\n")
  message(FATAL_ERROR "study.csv header: ${csv}")
endif()
if(NOT csv MATCHES "\n1,1,0,440,failed,,[^\n]*wave speed")
  message(FATAL_ERROR "study.csv: the failed run's reason is missing:\n${csv}")
endif()

# --allow-failures: the same account, exit 0; --json gives every pantograph and the governing.
execute_process(COMMAND ${CLI} study ${WORK_DIR}/wave.json --out ${WORK_DIR}/wave --jobs 1
                        --allow-failures --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err WORKING_DIRECTORY ${WORK_DIR})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "study --allow-failures --json: exit ${rc}\n${json}\n${err}")
endif()
string(JSON runs GET "${json}" runs)
string(JSON done GET "${json}" runs_done)
string(JSON failed GET "${json}" runs_failed)
string(JSON summary GET "${json}" summary)
string(JSON reason GET "${json}" failed_runs 0 reason)
string(JSON failed_run GET "${json}" failed_runs 0 run)
string(JSON governing GET "${json}" governing_pantograph)
if(NOT runs EQUAL 2 OR NOT done EQUAL 1 OR NOT failed EQUAL 1 OR NOT failed_run EQUAL 1
   OR NOT summary MATCHES "^1 of 2 runs done, 1 failed; governing pantograph: "
   OR NOT reason MATCHES "wave speed")
  message(FATAL_ERROR "study --json account: ${json}")
endif()
string(JSON pantographs LENGTH "${json}" points 0 pantographs)
string(JSON verdicts LENGTH "${json}" pantograph_verdicts)
if(NOT pantographs EQUAL 2 OR NOT verdicts EQUAL 2)
  message(FATAL_ERROR "study --json: not every pantograph: ${json}")
endif()
# The governing pantograph from the numbers, by the verdict's rule: the most failed checks, then
# the largest of σ / 0.3·Fm, Fm / Fm,max(280 km/h) = Fm / 146.048 N, 3σ / Fm and loss / NQ =
# loss / 0.2 % (the one run done is at 280 km/h), in parts per million (CMake has integers
# only: decimals are read as micro-units).
function(micro x out_var)
  if(x MATCHES "e-")
    set(${out_var} 0 PARENT_SCOPE)  # below a millionth
    return()
  endif()
  if(NOT x MATCHES "^([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "not a plain decimal: ${x}")
  endif()
  set(int "${CMAKE_MATCH_1}")
  string(SUBSTRING "${CMAKE_MATCH_3}000000" 0 6 frac)
  string(REGEX REPLACE "^0+([0-9])" "\\1" frac "${frac}")
  math(EXPR v "${int} * 1000000 + ${frac}")
  set(${out_var} ${v} PARENT_SCOPE)
endfunction()
set(best 0)
set(best_ppm -1)
set(best_fails -1)
foreach(p 0 1)
  string(JSON fm GET "${json}" points 0 pantographs ${p} statistics mean_N median)
  string(JSON sigma GET "${json}" points 0 pantographs ${p} statistics sigma_N median)
  string(JSON loss GET "${json}" points 0 pantographs ${p} statistics loss_percent median)
  string(JSON stored GET "${json}" pantograph_verdicts ${p} worst_limit_ratio)
  micro(${fm} fm_u)
  micro(${sigma} sigma_u)
  micro(${loss} loss_u)
  micro(${stored} stored_u)
  math(EXPR ppm "${sigma_u} * 10000000 / (3 * ${fm_u})")
  math(EXPR mean_ppm "${fm_u} * 1000 / 146048")
  math(EXPR loss_ppm "${loss_u} * 5")
  math(EXPR statmin_ppm "${sigma_u} * 3000000 / ${fm_u}")
  # The verdict's failed checks: σ > 0.3·Fm, Fm > Fm,max, Fm − 3σ ≤ 0, loss > NQ.
  set(fails 0)
  foreach(u ${ppm} ${mean_ppm} ${loss_ppm})
    if(u GREATER 1000000)
      math(EXPR fails "${fails} + 1")
    endif()
  endforeach()
  if(NOT statmin_ppm LESS 1000000)
    math(EXPR fails "${fails} + 1")
  endif()
  foreach(other ${mean_ppm} ${loss_ppm} ${statmin_ppm})
    if(other GREATER ppm)
      set(ppm ${other})
    endif()
  endforeach()
  math(EXPR diff "${ppm} - ${stored_u}")
  if(diff GREATER 20 OR diff LESS -20)
    message(FATAL_ERROR "pantograph ${p}: worst ratio ${stored}, expected ${ppm} ppm (Fm ${fm} N, σ ${sigma} N, loss ${loss} %)")
  endif()
  message(STATUS "pantograph ${p}: Fm ${fm} N, σ ${sigma} N, loss ${loss} %: worst ratio to a limit ${stored}, ${fails} checks failed")
  # The verdict's rule: the most failed checks, then the largest ratio.
  if(fails GREATER best_fails OR (fails EQUAL best_fails AND ppm GREATER best_ppm))
    set(best_fails ${fails})
    set(best_ppm ${ppm})
    math(EXPR best "${p} + 1")
  endif()
endforeach()
if(NOT governing EQUAL best)
  message(FATAL_ERROR "governing pantograph ${governing}, expected ${best}: ${json}")
endif()
message(STATUS "${summary}")
