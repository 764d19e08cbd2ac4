# Benchmarks (not tests): flail_bench prints particle-steps per second and peak memory for
# the settling problem that run_bench.sh also runs in LIGGGHTS; flail_bond_bench does the
# same (plus bond-steps per second) for the bonded fibres that run_bond_bench.sh also runs
# in LAMMPS; flail_workload_bench times a window of the study's workloads (run_pile_bench.sh,
# run_drum_bench.sh, run_threshing_bench.sh; the pile and the drum also in LAMMPS and
# LIGGGHTS); bench_kernels times the laws.
add_executable(flail_bench flail_bench.cpp settling_problem.hpp)
target_link_libraries(flail_bench PRIVATE flail_core CLI11::CLI11 flail_warnings)
set_target_properties(flail_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(flail_bond_bench flail_bond_bench.cpp fibre_problem.hpp)
target_link_libraries(flail_bond_bench PRIVATE flail_core CLI11::CLI11 flail_warnings)
set_target_properties(flail_bond_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(flail_workload_bench flail_workload_bench.cpp workload_window.hpp drum_problem.hpp pile_lammps.hpp lammps_granular.hpp)
target_link_libraries(flail_workload_bench PRIVATE flail_core CLI11::CLI11 flail_warnings)
set_target_properties(flail_workload_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE flail_core benchmark::benchmark_main flail_warnings)
set_target_properties(bench_kernels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Smoke tests of flail_workload_bench (what the scripts rely on; no timing is checked): a window
# of the drum problem, a state saved and read back (and refused for another scenario), a window
# from a `flail run` folder's checkpoint at another skin (its lists rebuilt: 2 rebuilds where the
# run had made 1), and the peer problems written (the LIGGGHTS drum, the LAMMPS pile of the
# accumulation rig).
if(FLAIL_BUILD_TESTS)
  set(bench_tmp ${CMAKE_CURRENT_BINARY_DIR}/workload_test)
  add_test(NAME Bench.WorkloadWindowOfTheDrum COMMAND flail_workload_bench --drum-particles 400 --steps 20)
  add_test(NAME Bench.WorkloadStateIsSavedReadBackAndRefusedForAnotherScenario
           COMMAND sh -c "set -e; mkdir -p '${bench_tmp}'; b='$<TARGET_FILE:flail_workload_bench>'; s='${bench_tmp}/drum.state'
                          $b --drum-particles 400 --warmup-steps 10 --save-state $s
                          $b --drum-particles 400 --load-state $s --steps 5 | grep -q '^state start step 11 '
                          ! $b --drum-particles 401 --load-state $s --steps 5")
  add_test(NAME Bench.WorkloadWindowFromARunCheckpointAtAnotherSkin
           COMMAND sh -c "set -e; d='${bench_tmp}/from-run'; rm -rf $d; b='$<TARGET_FILE:flail_workload_bench>'
                          '$<TARGET_FILE:flail>' run -q --out $d --stop-after-steps 20
                          grep -q 'neighbour_rebuilds' $d/timeseries.csv
                          $b --checkpoint $d --steps 5 | grep -q ' rebuilds 1 window_rebuilds 0 skin_m 0.00[0-9]* '
                          $b --checkpoint $d --steps 5 --skin-m 0.003 > $d/out.txt
                          grep -q '^state start step 21 ' $d/out.txt && grep -q ' rebuilds 2 window_rebuilds 0 skin_m 0.003 ' $d/out.txt
                          ! $b '${PROJECT_SOURCE_DIR}/scenarios/threshing/ci.yaml' --checkpoint $d --steps 5 2>/dev/null")
  add_test(NAME Bench.WorkloadWritesThePeerProblems
           COMMAND sh -c "set -e; d='${bench_tmp}/peers'; rm -rf $d; mkdir -p $d; b='$<TARGET_FILE:flail_workload_bench>'
                          $b --drum-particles 400 --write-liggghts-drum $d
                          test -s $d/drum.stl -a -s $d/casing.stl -a -s $d/data.drum -a -s $d/in.drum
                          sed 's/^  specimens: [0-9]*$/  specimens: 4/' '${PROJECT_SOURCE_DIR}/scenarios/study/accumulation-steepest-ascent.yaml' > $d/rig.yaml
                          '$<TARGET_FILE:flail>' calibrate $d/rig.yaml --print-scenario > $d/pile.yaml
                          $b $d/pile.yaml --warmup-steps 10 --write-lammps-pile $d
                          test $(grep -c . $d/bodies.rigid) -eq 6 && grep -q '^240 atoms$' $d/data.pile")
  set_tests_properties(Bench.WorkloadWindowOfTheDrum Bench.WorkloadStateIsSavedReadBackAndRefusedForAnotherScenario
                       Bench.WorkloadWindowFromARunCheckpointAtAnotherSkin
                       Bench.WorkloadWritesThePeerProblems PROPERTIES LABELS bench TIMEOUT 120 ENVIRONMENT OMP_WAIT_POLICY=passive)
endif()
