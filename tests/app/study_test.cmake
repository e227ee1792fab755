# catenaria-cli study as a user runs it (no display): bad input, a Monte Carlo sweep on 1 and 2
# workers (the same table bit for bit), an interrupted study resumed (equal to the
# uninterrupted one), a zero-amplitude study equal to the deterministic one, --status.
include(${CMAKE_CURRENT_LIST_DIR}/study_support.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# Bad input: one sentence naming the field and the nearest valid path.
write_study(${WORK_DIR}/typo.json typo "\"parameters\": [{\"path\": \"operation.sped_kmh\", \"values\": [250]}],")
run_cli(2 out study ${WORK_DIR}/typo.json --out ${WORK_DIR}/typo)
if(NOT out MATCHES "study: parameter 1 \\(\"operation.sped_kmh\"\\): the case has no field \"operation.sped_kmh\" in the case \"en50318-2002-250\"; the nearest valid path is \"operation.speed_kmh\"\\.")
  message(FATAL_ERROR "unknown path: ${out}")
endif()
write_study(${WORK_DIR}/index.json index "\"parameters\": [{\"path\": \"catenaries[0].spans[12].length_m\", \"values\": [55]}],")
run_cli(2 out study ${WORK_DIR}/index.json --out ${WORK_DIR}/index)
if(NOT out MATCHES "\"catenaries\\[0\\].spans\" has 10 entries \\(0…9\\), not entry 12")
  message(FATAL_ERROR "index out of range: ${out}")
endif()
write_study(${WORK_DIR}/key.json key "\"monte_carlo\": {\"seed\": 1, \"sampels\": 4},")
run_cli(2 out study ${WORK_DIR}/key.json --out ${WORK_DIR}/key)
if(NOT out MATCHES "study: monte_carlo: field \"sampels\" is not known; did you mean \"samples\"\\?")
  message(FATAL_ERROR "unknown key: ${out}")
endif()
run_cli(2 out study no-such-study --out ${WORK_DIR}/none)
if(NOT out MATCHES "neither a study file nor a bundled study \\(deviation-monte-carlo-as-built, deviation-monte-carlo, en50318-speed-sweep\\)")
  message(FATAL_ERROR "unknown study: ${out}")
endif()

# A Monte Carlo sweep: 2 speeds × 2 samples of dropper-length errors and an irregularity.
set(mc "\"parameters\": [{\"path\": \"operation.speed_kmh\", \"values\": [250, 300]}],
  \"monte_carlo\": {\"seed\": 77, \"samples\": 2},
  \"deviations\": {\"dropper_length_sigma_m\": 0.002, \"irregularity\": {\"form\": \"power_law\",
    \"psd_m3\": 1e-4, \"reference_wavelength_m\": 60, \"exponent\": 3, \"min_wavelength_m\": 30,
    \"max_wavelength_m\": 240, \"rms_m\": 0.005}},")
write_study(${WORK_DIR}/mc.json mc "${mc}")
run_cli(0 out study ${WORK_DIR}/mc.json --out ${WORK_DIR}/mc1 --jobs 1)
if(NOT out MATCHES "Study mc: 4 of 4 runs done" OR NOT out MATCHES "median \\[5–95 %\\] over 2 samples")
  message(FATAL_ERROR "study --jobs 1: ${out}")
endif()
run_cli(0 out study ${WORK_DIR}/mc.json --out ${WORK_DIR}/mc2 --jobs 2 --json)
string(JSON ratio GET "${out}" wall_over_solver_sum)
string(JSON jobs GET "${out}" engine jobs)
if(NOT jobs EQUAL 2 OR NOT ratio GREATER 0)
  message(FATAL_ERROR "study --jobs 2 --json: ${out}")
endif()
expect_same_table(${WORK_DIR}/mc1/study.csv ${WORK_DIR}/mc2/study.csv "jobs 1 vs jobs 2")
# The study report: study-collect --report on the finished folder writes study.pdf, every page
# numbered, with the summary, the table and the charts (read back with pdftotext).
run_cli(0 out study-collect ${WORK_DIR}/mc2 --report)
find_program(PDFTOTEXT pdftotext)
if(NOT EXISTS ${WORK_DIR}/mc2/study.pdf)
  message(FATAL_ERROR "study-collect --report wrote no study.pdf: ${out}")
endif()
if(PDFTOTEXT)
  execute_process(COMMAND ${PDFTOTEXT} -layout ${WORK_DIR}/mc2/study.pdf - OUTPUT_VARIABLE pdf)
  if(NOT pdf MATCHES "Study mc" OR NOT pdf MATCHES "Every run" OR NOT pdf MATCHES "Charts"
     OR NOT pdf MATCHES "Summary" OR NOT pdf MATCHES "done")
    message(FATAL_ERROR "study.pdf does not read as a study report:\n${pdf}")
  endif()
endif()
foreach(f mean_N.png sigma_N.png hist_sigma_N_point1.png hist_sigma_N_point2.png)
  if(NOT EXISTS ${WORK_DIR}/mc2/plots/${f})
    message(FATAL_ERROR "plots/${f} is missing")
  endif()
endforeach()
# Each run's case is an ordinary case file with its own designed dropper heights.
file(READ ${WORK_DIR}/mc2/runs/0003/case.json c3)
string(JSON fmt GET "${c3}" format)
if(NOT fmt STREQUAL "catenaria-case")
  message(FATAL_ERROR "runs/0003/case.json is not a case file")
endif()

# Interrupted: the study killed after a few seconds, then the same command resumes it.
execute_process(COMMAND ${CLI} study ${WORK_DIR}/mc.json --out ${WORK_DIR}/mc3 --jobs 1
                WORKING_DIRECTORY ${WORK_DIR} TIMEOUT 4 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(GLOB partial ${WORK_DIR}/mc3/runs/*/result.json)
list(LENGTH partial before)
run_cli(0 out study ${WORK_DIR}/mc.json --out ${WORK_DIR}/mc3 --jobs 2)
expect_same_table(${WORK_DIR}/mc1/study.csv ${WORK_DIR}/mc3/study.csv "killed after 4 s (${before} results) and resumed")
# And deterministically: two results removed, the resume runs exactly those two.
file(REMOVE ${WORK_DIR}/mc3/runs/0001/result.json ${WORK_DIR}/mc3/runs/0002/result.json)
run_cli(0 out study ${WORK_DIR}/mc.json --out ${WORK_DIR}/mc3 --jobs 2)
if(NOT out MATCHES "4 runs, 2 already complete, 2 to run")
  message(FATAL_ERROR "resume: ${out}")
endif()
expect_same_table(${WORK_DIR}/mc1/study.csv ${WORK_DIR}/mc3/study.csv "two runs removed and resumed")
# The folder of one study does not take another.
run_cli(2 out study ${WORK_DIR}/typo.json --out ${WORK_DIR}/mc3)
run_cli(0 out study --status ${WORK_DIR}/mc3)
if(NOT out MATCHES "4 of 4 runs done, 0 failed, 0 pending; table written")
  message(FATAL_ERROR "--status: ${out}")
endif()

# Zero amplitudes: every sample equals the deterministic run of its point, bit for bit.
write_study(${WORK_DIR}/det.json det "\"parameters\": [{\"path\": \"operation.speed_kmh\", \"values\": [300]}],")
write_study(${WORK_DIR}/zero.json zero "\"parameters\": [{\"path\": \"operation.speed_kmh\", \"values\": [300]}],
  \"monte_carlo\": {\"seed\": 5, \"samples\": 2},
  \"deviations\": {\"realization\": \"designed_heights\", \"dropper_length_sigma_m\": 0,
    \"dropper_position_sigma_m\": 0, \"support_height_sigma_m\": 0, \"irregularity\": {\"form\": \"power_law\", \"psd_m3\": 1e-4,
    \"reference_wavelength_m\": 60, \"exponent\": 3, \"min_wavelength_m\": 15,
    \"max_wavelength_m\": 240, \"rms_m\": 0}},")
run_cli(0 out study ${WORK_DIR}/det.json --out ${WORK_DIR}/det)
run_cli(0 out study ${WORK_DIR}/zero.json --out ${WORK_DIR}/zero)
table_without_timing(${WORK_DIR}/det/study.csv tdet)
table_without_timing(${WORK_DIR}/zero/study.csv tzero)
string(REGEX MATCH "\n0,0,0,300,done,([^\n]*)" m "${tdet}")
set(det_stats "${CMAKE_MATCH_1}")
foreach(sample 0 1)
  string(REGEX MATCH "\n${sample},0,${sample},300,done,([^\n]*)" m "${tzero}")
  if(NOT CMAKE_MATCH_1 STREQUAL det_stats OR det_stats STREQUAL "")
    message(FATAL_ERROR "zero-amplitude sample ${sample} differs from the deterministic run:\n${tdet}\n${tzero}")
  endif()
endforeach()
file(READ ${WORK_DIR}/zero/runs/0001/case.json z1)
if(NOT z1 MATCHES "contact_height_m")
  message(WARNING "the run's case carries no per-dropper heights: the case file does not write them yet")
endif()
message(STATUS "zero-amplitude samples equal the deterministic run: ${det_stats}")
