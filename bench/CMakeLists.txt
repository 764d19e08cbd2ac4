# Benchmarks (not tests): flail_bench prints particle-steps per second and peak memory for
# the settling problem that run_bench.sh also runs in LIGGGHTS; flail_bond_bench does the
# same (plus bond-steps per second) for the bonded fibres that run_bond_bench.sh also runs
# in LAMMPS; bench_kernels times the laws.
add_executable(flail_bench flail_bench.cpp settling_problem.hpp)
target_link_libraries(flail_bench PRIVATE flail_core CLI11::CLI11 flail_warnings)
set_target_properties(flail_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(flail_bond_bench flail_bond_bench.cpp fibre_problem.hpp)
target_link_libraries(flail_bond_bench PRIVATE flail_core CLI11::CLI11 flail_warnings)
set_target_properties(flail_bond_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE flail_core benchmark::benchmark_main flail_warnings)
set_target_properties(bench_kernels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
