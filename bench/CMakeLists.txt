# Benchmarks: built with the project, never run by the test suite.
add_executable(bench_branching bench_branching.cpp)
target_link_libraries(bench_branching PRIVATE cubemono::branching)
add_executable(bench_lattice bench_lattice.cpp)
target_link_libraries(bench_lattice PRIVATE cubemono::lattice_checks)
add_executable(bench_spectrum bench_spectrum.cpp)
target_link_libraries(bench_spectrum PRIVATE cubemono::spectrum)
target_include_directories(bench_spectrum PRIVATE ${PROJECT_SOURCE_DIR}/tools)
