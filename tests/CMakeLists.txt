# One Catch2 executable per library, tests mirroring the source folders.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(heddle_test_main OBJECT main.cpp)
target_link_libraries(heddle_test_main PUBLIC Catch2::Catch2 heddle_options)

function(heddle_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE heddle_test_main Catch2::Catch2 heddle_options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 300)
endfunction()

heddle_test_executable(heddle_core_tests core/test_input_error.cpp core/test_atomic_file.cpp
  harness/test_loom_card.cpp harness/test_case_reader.cpp harness/test_harness_layout.cpp harness/test_isolated_heddle.cpp
  results/test_plot_math.cpp results/test_vtu_writer.cpp results/test_report.cpp)
target_link_libraries(heddle_core_tests PRIVATE heddle::core)
target_sources(heddle_core_tests PRIVATE harness/test_wif.cpp harness/test_weave_generator.cpp
  harness/test_fuzz_corpus.cpp)

heddle_test_executable(heddle_full_tests
  full/test_section.cpp
  full/test_director_strain.cpp
  full/test_section_law.cpp
  full/test_beam_element.cpp
  full/test_block_sparsity.cpp
  full/test_loads.cpp
  full/test_gmres.cpp
  full/test_block_lu.cpp
  full/test_linear_solver.cpp
  full/test_newton.cpp
  full/test_elastica.cpp
  full/test_beam_cases.cpp
  full/test_broad_phase.cpp
  full/test_normal_law.cpp
  full/test_friction_law.cpp
  full/test_contact_element.cpp
  full/test_contact_detection.cpp
  full/test_contact_term.cpp
  full/test_harness_terms.cpp
  full/test_harness_checkpoint.cpp
  full/test_heddle_case.cpp
  full/test_harness_vtu.cpp
  full/test_split_simulation.cpp
  full/test_harness_simulation.cpp
)
target_link_libraries(heddle_full_tests PRIVATE heddle::full)

heddle_test_executable(heddle_reduced_tests reduced/test_reduced_basis.cpp)
target_link_libraries(heddle_reduced_tests PRIVATE heddle::reduced)

heddle_test_executable(heddle_training_tests training/test_pod.cpp)
target_link_libraries(heddle_training_tests PRIVATE heddle::training)

# The command line as a user meets it: help, bad input, verification.
add_test(NAME "cli: --help" COMMAND heddle --help)
add_test(NAME "cli: verify cantilever --help" COMMAND heddle verify cantilever --help)
add_test(NAME "cli: bad argument exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=verify;cantilever;--load;abc" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: out-of-range argument exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=verify;rollup;--elements;0" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: unknown command exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=frobnicate" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: verify all" COMMAND heddle verify all)
add_test(NAME "cli: verify crossing --json" COMMAND heddle verify crossing --mu 0.21 --load 6.1 --json)
add_test(NAME "cli: verify heddle --json" COMMAND heddle verify heddle --lift 0.03 --front 0.17 --back 0.9 --tension 0.6 --json)
add_test(NAME "cli: simulate --help" COMMAND heddle simulate --help)
add_test(NAME "cli: simulate a missing case exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=simulate;no-such-case.toml;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate-missing"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/simulate-missing -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: simulate with a ragged loom card exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=simulate;${PROJECT_SOURCE_DIR}/cases/interlock-28/case.toml;--loom-card;${PROJECT_SOURCE_DIR}/cases/interlock-28/loom-card-as-printed.txt;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate-ragged"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/simulate-ragged -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: simulate with a card of the wrong width exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=simulate;${PROJECT_SOURCE_DIR}/cases/interlock-28/case.toml;--loom-card;${PROJECT_SOURCE_DIR}/cases/single-heddle/loom-card.csv;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate-width"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/simulate-width -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# Results people look at (docs/results.md): the ParaView series and report.html of a run of seconds
# (tests/cases/tiny-pair) parsed as XML, read by VTK and rendered in headless Chromium, and the report
# of a made-up run at the paper's size (28 heddles, 3,610 steps). Chromium and VTK tests are skipped
# (exit 77) only when those are not installed; scripts/quickstart.sh test installs both.
find_package(Python3 COMPONENTS Interpreter)
find_program(HEDDLE_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)  # Debian's, for python3-vtk9
if(Python3_Interpreter_FOUND)
  if(NOT HEDDLE_SYSTEM_PYTHON)
    set(HEDDLE_SYSTEM_PYTHON ${Python3_EXECUTABLE})
  endif()
  set(results_src ${CMAKE_CURRENT_SOURCE_DIR}/results)
  set(tiny ${CMAKE_CURRENT_BINARY_DIR}/results-tiny-pair)
  set(synthetic ${CMAKE_CURRENT_BINARY_DIR}/results-synthetic)
  add_test(NAME "results: simulate tiny-pair" COMMAND ${CMAKE_COMMAND} -DOUT=${tiny} -DCMD=$<TARGET_FILE:heddle>
           "-DARGS=simulate;${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/case.toml;--out;${tiny};--vtu-every;3"
           -P ${results_src}/run_fresh.cmake)
  set_tests_properties("results: simulate tiny-pair" PROPERTIES FIXTURES_SETUP results_tiny TIMEOUT 600)
  add_test(NAME "results: ParaView series parses as XML, counts and arrays as the case says"
           COMMAND ${Python3_EXECUTABLE} ${results_src}/check_vtu_series.py ${tiny}
                   ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/case.toml 3)
  add_test(NAME "results: steps.csv agrees with efforts.csv, summary.json and the case"
           COMMAND ${Python3_EXECUTABLE} ${results_src}/check_steps_csv.py ${tiny}
                   ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/case.toml)
  add_test(NAME "results: ParaView series reads in VTK"
           COMMAND ${HEDDLE_SYSTEM_PYTHON} ${results_src}/check_vtu_vtk.py ${tiny})
  add_test(NAME "results: report of the tiny run renders in Chromium"
           COMMAND ${Python3_EXECUTABLE} ${results_src}/check_report_chromium.py ${tiny}/report.html
                   ${results_src}/tiny-pair-expected.json)
  set_tests_properties("results: ParaView series parses as XML, counts and arrays as the case says"
                       "results: steps.csv agrees with efforts.csv, summary.json and the case"
                       "results: ParaView series reads in VTK" "results: report of the tiny run renders in Chromium"
                       PROPERTIES FIXTURES_REQUIRED results_tiny SKIP_RETURN_CODE 77)
  add_test(NAME "results: synthetic 28-heddle run" COMMAND ${Python3_EXECUTABLE} ${results_src}/make_synthetic_run.py
                                                           ${synthetic})
  add_test(NAME "results: heddle report of the synthetic run" COMMAND heddle report ${synthetic})
  add_test(NAME "results: report of 28 heddles x 3,610 steps renders in Chromium"
           COMMAND ${Python3_EXECUTABLE} ${results_src}/check_report_chromium.py ${synthetic}/report.html
                   ${synthetic}/expected.json)
  set_tests_properties("results: synthetic 28-heddle run" PROPERTIES FIXTURES_SETUP results_synthetic)
  set_tests_properties("results: heddle report of the synthetic run" PROPERTIES FIXTURES_REQUIRED results_synthetic
                       FIXTURES_SETUP results_synthetic_report)
  set_tests_properties("results: report of 28 heddles x 3,610 steps renders in Chromium" PROPERTIES
                       FIXTURES_REQUIRED results_synthetic_report SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
add_test(NAME "cli: report --help" COMMAND heddle report --help)
add_test(NAME "cli: report of a missing folder exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=report;no-such-folder" -DNOT_CREATED=no-such-folder -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: report of a bad efforts.csv exits 2, nothing written" COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=report;${CMAKE_CURRENT_SOURCE_DIR}/results/bad-run;--out;${CMAKE_CURRENT_BINARY_DIR}/bad-report.html"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/bad-report.html -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: simulate --vtu-every -1 exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=simulate;${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/case.toml;--vtu-every;-1;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate-vtu-every"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/simulate-vtu-every -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# A run killed with SIGKILL mid-way and resumed ends with the uninterrupted run's efforts.csv;
# damaged or foreign checkpoints are refused with exit 2.
add_test(NAME "cli: simulate killed and resumed gives the same efforts"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_after_kill.sh $<TARGET_FILE:heddle>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-heddle.toml ${CMAKE_CURRENT_BINARY_DIR}/resume-after-kill)
set_tests_properties("cli: simulate killed and resumed gives the same efforts" PROPERTIES TIMEOUT 600)
add_test(NAME "cli: simulate --trace-newton logs every iterate and changes nothing"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/newton_trace.sh $<TARGET_FILE:heddle>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/case.toml ${CMAKE_CURRENT_BINARY_DIR}/newton-trace)
add_test(NAME "cli: simulate without a case or --resume exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=simulate;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate-nocase"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/simulate-nocase -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
if(Python3_Interpreter_FOUND)
  add_test(NAME "results: ParaView series of a killed and resumed run lists every step once"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results/series_after_resume.sh $<TARGET_FILE:heddle>
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-heddle.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/results-resume)
  set_tests_properties("results: ParaView series of a killed and resumed run lists every step once"
                       PROPERTIES TIMEOUT 600)
endif()


# Loom cards from the tools designers use (docs/loom-cards.md): WIF, heddle card convert, heddle weave.
set(HEDDLE_CARDS ${CMAKE_CURRENT_SOURCE_DIR}/cards)
set(HEDDLE_EXPECT_EXIT ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME "cli: card convert --help" COMMAND heddle card convert --help)
add_test(NAME "cli: weave --help" COMMAND heddle weave --help)
add_test(NAME "cli: card convert a WIF with a tie-up gives the hand-worked card" COMMAND ${CMAKE_COMMAND}
         -DHEDDLE=$<TARGET_FILE:heddle> -DIN=${HEDDLE_CARDS}/twill-8.wif -DEXPECT=${HEDDLE_CARDS}/twill-8.csv
         "-DVIA=csv" -DDIR=${CMAKE_CURRENT_BINARY_DIR}/card-twill -P ${CMAKE_CURRENT_SOURCE_DIR}/card_round_trip.cmake)
add_test(NAME "cli: card convert --ends 2,4 keeps those ends in that order" COMMAND ${CMAKE_COMMAND}
         -DHEDDLE=$<TARGET_FILE:heddle> -DIN=${HEDDLE_CARDS}/twill-8.wif -DEXPECT=${HEDDLE_CARDS}/twill-8-ends-2-4.csv
         "-DVIA=wif" "-DOPTS=--ends;2,4" -DDIR=${CMAKE_CURRENT_BINARY_DIR}/card-ends -P ${CMAKE_CURRENT_SOURCE_DIR}/card_round_trip.cmake)
add_test(NAME "cli: card convert --ends past the card's width exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=card;convert;${HEDDLE_CARDS}/twill-8.wif;${CMAKE_CURRENT_BINARY_DIR}/ends-9.csv;--ends;1-9"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/ends-9.csv -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: card convert CSV -> WIF -> CSV and CSV -> table -> CSV are unchanged" COMMAND ${CMAKE_COMMAND}
         -DHEDDLE=$<TARGET_FILE:heddle> -DIN=${PROJECT_SOURCE_DIR}/cases/interlock-28/loom-card.csv
         -DEXPECT=${PROJECT_SOURCE_DIR}/cases/interlock-28/loom-card.csv "-DVIA=wif;txt"
         -DDIR=${CMAKE_CURRENT_BINARY_DIR}/card-round-trip -P ${CMAKE_CURRENT_SOURCE_DIR}/card_round_trip.cmake)
foreach(arch layer-to-layer through-thickness orthogonal)
  add_test(NAME "cli: weave ${arch} writes the same card as CSV and as WIF" COMMAND ${CMAKE_COMMAND}
           -DHEDDLE=$<TARGET_FILE:heddle> "-DARGS=-a;${arch};-l;3;-c;3,3,3,3;-p;36"
           -DDIR=${CMAKE_CURRENT_BINARY_DIR}/weave-${arch} -P ${CMAKE_CURRENT_SOURCE_DIR}/weave_formats.cmake)
endforeach()
add_test(NAME "cli: card convert of a bad WIF exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=card;convert;${HEDDLE_CARDS}/bad-shaft.wif;${CMAKE_CURRENT_BINARY_DIR}/bad-shaft.csv"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/bad-shaft.csv -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: card convert of the paper's ragged print exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=card;convert;${PROJECT_SOURCE_DIR}/cases/interlock-28/loom-card-as-printed.txt;${CMAKE_CURRENT_BINARY_DIR}/ragged.wif"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/ragged.wif -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: card convert of a missing file exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=card;convert;${HEDDLE_CARDS}/no-such.wif;${CMAKE_CURRENT_BINARY_DIR}/missing.csv"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/missing.csv -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: card convert to an unknown extension exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=card;convert;${HEDDLE_CARDS}/twill-8.csv;${CMAKE_CURRENT_BINARY_DIR}/card.xlsx"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/card.xlsx -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: card convert --format bogus exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=card;convert;${HEDDLE_CARDS}/twill-8.csv;${CMAKE_CURRENT_BINARY_DIR}/bogus.csv;--format;bogus"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/bogus.csv -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: weave with one layer exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=weave;-a;orthogonal;-l;1;-c;4,4;-p;8;-o;${CMAKE_CURRENT_BINARY_DIR}/weave-1.csv"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/weave-1.csv -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: weave with bad --columns exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=weave;-a;orthogonal;-l;4;-c;4,x;-p;8;-o;${CMAKE_CURRENT_BINARY_DIR}/weave-x.csv"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/weave-x.csv -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: weave of an unknown architecture exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=weave;-a;satin;-l;4;-c;4,4;-p;8;-o;${CMAKE_CURRENT_BINARY_DIR}/weave-satin.csv"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/weave-satin.csv -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: weave with a weft nothing holds exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=weave;-a;orthogonal;-l;4;-c;4;-p;8;-o;${CMAKE_CURRENT_BINARY_DIR}/weave-loose.wif"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/weave-loose.wif -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: simulate with a WIF card of the wrong width exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=simulate;${PROJECT_SOURCE_DIR}/cases/interlock-28/case.toml;--loom-card;${HEDDLE_CARDS}/twill-8.wif;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate-wif-width"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/simulate-wif-width -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: simulate with a bad WIF card exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=simulate;${PROJECT_SOURCE_DIR}/cases/interlock-28/case.toml;--loom-card;${HEDDLE_CARDS}/bad-shaft.wif;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate-bad-wif"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/simulate-bad-wif -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: simulate --columns 2 gives that column's rows of the whole run"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_columns.sh $<TARGET_FILE:heddle>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/case.toml ${CMAKE_CURRENT_BINARY_DIR}/simulate-columns)
set_tests_properties("cli: simulate --columns 2 gives that column's rows of the whole run" PROPERTIES TIMEOUT 600)
add_test(NAME "cli: simulate --columns naming a column the case lacks exits 2" COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:heddle> -DEXPECT=2
         "-DARGS=simulate;${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/case.toml;--columns;1,3;--out;${CMAKE_CURRENT_BINARY_DIR}/simulate-bad-columns"
         -DNOT_CREATED=${CMAKE_CURRENT_BINARY_DIR}/simulate-bad-columns -P ${HEDDLE_EXPECT_EXIT})
add_test(NAME "cli: simulate with a WIF card equals the CSV card"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_wif.sh $<TARGET_FILE:heddle>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/case.toml ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-pair/loom-card.csv
                 ${CMAKE_CURRENT_BINARY_DIR}/simulate-wif)
set_tests_properties("cli: simulate with a WIF card equals the CSV card" PROPERTIES TIMEOUT 600)
