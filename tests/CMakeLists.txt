include(Catch)

add_library(cubemono_test_main STATIC main.cpp numdiff.cpp)
target_link_libraries(cubemono_test_main PUBLIC Catch2::Catch2)
target_include_directories(cubemono_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cubemono_test_main PUBLIC
  CATCH_CONFIG_ENABLE_OPTIONAL_STRINGMAKER
  CUBEMONO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CUBEMONO_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
# The test code itself at -O1: it sets problems up and compares results, and the work is in the
# libraries (at the build's own level); -O3 on Catch's and Eigen's templates in 50 test files cost
# a third more compile time for no measurable run time. Catch's header is precompiled once and
# reused by every test executable (same flags, so the compilers accept it); main.cpp, which
# compiles Catch's implementation, cannot use it.
# The precompiled header must be compiled as the test files are: neither gets the -fPIC of the
# libraries (CMAKE_POSITION_INDEPENDENT_CODE) nor an explicit -fPIE, so both take the compiler's
# default.
target_compile_options(cubemono_test_main PUBLIC -O1)
set_target_properties(cubemono_test_main PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_precompile_headers(cubemono_test_main PRIVATE <catch2/catch.hpp>)
# main.cpp defines CATCH_CONFIG_RUNNER before its include, so it is compiled alone in unity builds too.
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)

# A build that runs part of the suite (tools/test-builds.sh's clang build) names the executables
# that hold its tests; the others are left out of `all`. Catch then registers each of them as one
# test named test_<module>_NOT_BUILT-..., which such a build does not select.
set(CUBEMONO_TEST_TARGETS "" CACHE STRING "the test executables to build (test_<module>;...), empty for all")

# One test executable per module, mirroring src/.
function(cubemono_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  if(CUBEMONO_TEST_TARGETS AND NOT "test_${name}" IN_LIST CUBEMONO_TEST_TARGETS)
    set_target_properties(test_${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
  set_target_properties(test_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests POSITION_INDEPENDENT_CODE OFF)
  target_link_libraries(test_${name} PRIVATE cubemono_test_main ${ARG_DEPS})
  target_precompile_headers(test_${name} REUSE_FROM cubemono_test_main)
  catch_discover_tests(test_${name} TEST_PREFIX "${name}: ")
endfunction()

cubemono_test(exact SOURCES exact/test_rational.cpp exact/test_qsqrt2.cpp exact/test_cyclotomic8.cpp exact/test_cyclotomic.cpp
              exact/test_quaternion.cpp exact/test_matrix.cpp DEPS cubemono::exact)
cubemono_test(group SOURCES group/test_cube_groups.cpp group/test_polyhedral_groups.cpp DEPS cubemono::group)
cubemono_test(character_table SOURCES group/test_character_table.cpp group/test_polyhedral_characters.cpp group/test_polyhedral_verification.cpp DEPS cubemono::branching)
cubemono_test(representation SOURCES group/test_representation.cpp group/test_polyhedral_representation.cpp DEPS cubemono::representation cubemono::branching)
cubemono_test(branching SOURCES group/test_branching.cpp DEPS cubemono::branching)
cubemono_test(ball SOURCES ball/test_ball.cpp DEPS cubemono::ball)
cubemono_test(independent SOURCES certify/test_independent_lattice.cpp DEPS cubemono::checker cubemono::spectrum cubemono::branching cubemono::lowest_landau_level)
cubemono_test(input_files SOURCES io/test_input_files.cpp DEPS cubemono::io)
cubemono_test(certificate_file SOURCES io/test_certificate_file.cpp DEPS cubemono::io)
cubemono_test(folder_write SOURCES core/test_folder_write.cpp DEPS cubemono::folder_write cubemono::exact)
cubemono_test(decimal SOURCES core/test_decimal.cpp DEPS cubemono::butterfly cubemono::continuum)
cubemono_test(latex SOURCES output/test_latex.cpp DEPS cubemono::output)
cubemono_test(npy SOURCES io/test_npy.cpp DEPS cubemono::io)
cubemono_test(vectors_export SOURCES output/test_vectors_export.cpp DEPS cubemono::output)
cubemono_test(certificate SOURCES proofs/test_certificates.cpp certify/test_json_schema.cpp DEPS cubemono::certificates)
cubemono_test(lll_certificates SOURCES proofs/test_lll_certificates.cpp DEPS cubemono::lll_certificates cubemono::checker)
cubemono_test(tools SOURCES tools/test_cli.cpp tools/commands/test_exact.cpp tools/commands/test_certificates.cpp
              tools/commands/test_lattice.cpp tools/commands/test_spectrum.cpp tools/commands/test_studies.cpp
              tools/commands/test_figures.cpp tools/commands/test_surfaces.cpp tools/commands/test_slepc_backend.cpp tools/commands/test_shards.cpp tools/commands/test_provenance.cpp tools/test_writes.cpp tools/test_readme.cpp tools/test_glossary.cpp tools/test_numdiff.cpp DEPS cubemono::exact nlohmann_json::nlohmann_json)
if(CUBEMONO_HAVE_SLEPC)
  target_compile_definitions(test_tools PRIVATE CUBEMONO_HAVE_SLEPC=1 CUBEMONO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
target_include_directories(test_tools PRIVATE ${PROJECT_SOURCE_DIR}/tools)  # cli/process_tuning.h (GMP allocation functions), cli/ headers
add_dependencies(test_tools cubemono verify-branching)

add_test(NAME latex_tables_compile_with_pdflatex
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output/compile_tables.sh ${PROJECT_SOURCE_DIR}/tables
                 ${CMAKE_BINARY_DIR}/latex_compile)
cubemono_test(cube_lattice SOURCES lattice/test_cube_lattice.cpp DEPS cubemono::cube_lattice cubemono::output)
cubemono_test(gauge_field SOURCES lattice/test_gauge_field.cpp DEPS cubemono::gauge_field)
cubemono_test(gauge_rotation SOURCES lattice/test_gauge_rotation.cpp DEPS cubemono::lattice_checks cubemono::hamiltonian cubemono::branching)
cubemono_test(surface SOURCES surface/test_polyhedron.cpp surface/test_surface_mesh.cpp surface/test_surface_field.cpp
              surface/test_surface_spectrum.cpp surface/test_surface_sectors.cpp surface/test_surface_labels.cpp surface/test_surface_cross_check.cpp
              surface/test_surface_proof.cpp surface/test_cube_instance.cpp
              DEPS cubemono::surface cubemono::eigensolver cubemono::spectrum cubemono::cross_check cubemono::surface_landau_level cubemono::report)
cubemono_test(hamiltonian SOURCES lattice/test_hamiltonian.cpp DEPS cubemono::hamiltonian cubemono::output)
cubemono_test(eigensolver SOURCES numeric/test_eigensolver.cpp numeric/test_external_solver.cpp numeric/test_supernodal_ldlt.cpp numeric/test_dense_eigenvalues.cpp DEPS cubemono::eigensolver)
cubemono_test(extrapolation SOURCES numeric/test_extrapolation.cpp DEPS cubemono::extrapolation)
cubemono_test(spectrum SOURCES spectrum/test_spectrum.cpp DEPS cubemono::spectrum cubemono::report)
cubemono_test(cross_check SOURCES spectrum/test_cross_check.cpp DEPS cubemono::cross_check)
cubemono_test(oracle SOURCES analysis/test_oracle.cpp DEPS cubemono::oracle cubemono::output)
cubemono_test(claims SOURCES analysis/test_claims.cpp analysis/test_surface_claims.cpp DEPS cubemono::claims cubemono::output)
cubemono_test(corner_states SOURCES analysis/test_corner_states.cpp DEPS cubemono::corner_states cubemono::output)
cubemono_test(butterfly SOURCES analysis/test_butterfly.cpp DEPS cubemono::butterfly cubemono::output)
cubemono_test(surface_figure_studies SOURCES analysis/test_surface_figure_studies.cpp DEPS cubemono::surface_figure_studies)
cubemono_test(continuum SOURCES analysis/test_continuum.cpp DEPS cubemono::continuum cubemono::output)
cubemono_test(shards SOURCES analysis/test_shards.cpp DEPS cubemono::shards)
cubemono_test(lowest_landau_level SOURCES analysis/test_lowest_landau_level.cpp DEPS cubemono::lowest_landau_level)

if(EXISTS /usr/bin/python3)
  set(CUBEMONO_TEST_PYTHON /usr/bin/python3)
else()
  set(CUBEMONO_TEST_PYTHON python3)
endif()

# The layering, read from the #include lines (tests/architecture/check_layers.py): no include runs
# upward, and certify/ (the independent checker) reaches only core/, exact/ and ball/. The self-test
# plants one violation of each rule in a scratch tree and expects each caught.
add_test(NAME architecture:layers COMMAND ${CUBEMONO_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py
                                          ${PROJECT_SOURCE_DIR}/src)
add_test(NAME architecture:layers:self-test COMMAND ${CUBEMONO_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py --self-test)

# Every figure's data and images at small sizes, checked one property per figure (tests/tools/check_figures.py).
add_test(NAME figures:quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/figures_quick.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                                    ${PROJECT_SOURCE_DIR} ${CUBEMONO_TEST_PYTHON})
set_tests_properties(figures:quick PROPERTIES LABELS figures)

# The Python module, through pytest with Debian's python3.
if(CUBEMONO_BUILD_PYTHON)
  add_test(NAME python:pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python:pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python" LABELS python
                                                RESOURCE_LOCK python_module)
endif()

# The installed CMake package, used by examples/oracle_consumer through find_package(cubemono).
# pip install --no-build-isolation . into a fresh virtual environment (pyproject.toml).
if(CUBEMONO_BUILD_PYTHON)
  add_test(NAME python:pip_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # It brings build/python's module up to date (cmake --build): not while pytest loads it.
  set_tests_properties(python:pip_install PROPERTIES LABELS "python;package" RESOURCE_LOCK python_module)
endif()
add_test(NAME package:oracle_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package:oracle_consumer PROPERTIES LABELS package)

# Every committed exact certificate, edited one value or structure at a time (all edits of the small
# ones, a seeded sample of the large ones), and six of the numerical ones (both groups, a null
# Sylvester shift, the largest M, and M = 7, whose N_d once could be edited into a pass): each edit
# answered by exit 1 or 2, never a PASS, a crash or a hang (mutate_certificates.py --all makes every
# edit). Label "mutation": the sanitizer build leaves them out (each checker run is 10-40 times
# slower there; its fuzz_certificate harness feeds the checker hostile files instead).
add_test(NAME certificates:mutation
         COMMAND ${CUBEMONO_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/certify/mutate_certificates.py
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/cubemono ${PROJECT_SOURCE_DIR}/proofs --sample 250 --jobs 2)
set(levels ${PROJECT_SOURCE_DIR}/proofs/lowest_landau_level)
add_test(NAME certificates:mutation:lowest_landau_level
         COMMAND ${CUBEMONO_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/certify/mutate_certificates.py
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/cubemono ${levels}/M_00.json ${levels}/M_01.json ${levels}/M_05.json ${levels}/M_07.json
                 ${levels}/M_24.json ${levels}/M_30.json --sample 120 --jobs 2)
set_tests_properties(certificates:mutation certificates:mutation:lowest_landau_level PROPERTIES TIMEOUT 1200 LABELS mutation)
