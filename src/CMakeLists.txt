# cubemono's libraries, one folder per layer and one static library per module. A module may use
# the modules of its own layer that come before it and those of the layers below; never above:
#
#   core -> exact -> ball -> group -> lattice -> numeric -> spectrum -> analysis -> certify -> proofs -> io -> output -> tools/
#
# numeric (the eigensolver) uses only Eigen; ball (the ball-arithmetic proofs) only exact, Arb and
# Eigen's ordering; the certificate checker (certify/) uses only the exact and ball layers and the
# JSON reader, so that it cannot call the code whose results it re-checks; proofs/ (the generators of
# the certificates) sits above it. tests/architecture/check_layers.py holds the includes to this order.
# Headers are included as "cubemono/<layer>/<file>.h" from src/.
#
# Every module is installed and exported as cubemono::<name> (see the package rules at the end).
function(cubemono_export name)
  set_target_properties(cubemono_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS cubemono_${name} EXPORT cubemonoTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set_property(GLOBAL APPEND PROPERTY CUBEMONO_MODULES cubemono_${name})
endfunction()

function(cubemono_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(cubemono_${name} STATIC ${ARG_SOURCES})
  add_library(cubemono::${name} ALIAS cubemono_${name})
  target_include_directories(cubemono_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(cubemono_${name} PUBLIC ${ARG_DEPS})
  # Code that uses Eigen types across cubemono's interfaces must be compiled with the same vector
  # units (Eigen's alignment of fixed-size and dynamic objects depends on them: a consumer without
  # AVX frees a library's AVX-aligned matrix with the wrong allocator): every module carries the
  # flag it was built with to whoever links it, alone or through cubemono::cubemono.
  if(CUBEMONO_NATIVE AND CUBEMONO_HAS_MARCH_NATIVE)
    target_compile_options(cubemono_${name} INTERFACE -march=native)
  endif()
  cubemono_export(${name})
endfunction()

function(cubemono_header_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_library(cubemono_${name} INTERFACE)
  add_library(cubemono::${name} ALIAS cubemono_${name})
  target_include_directories(cubemono_${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(cubemono_${name} INTERFACE ${ARG_DEPS})
  cubemono_export(${name})
endfunction()

set(L ${CMAKE_CURRENT_SOURCE_DIR}/cubemono)

# core: the verdict type every check returns, the one JSON type, the input rules.
cubemono_header_module(core DEPS nlohmann_json::nlohmann_json)
# core: the version and the git commit every output records (the commit read at every build).
set(CUBEMONO_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(cubemono_commit_stamp ALL
                  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${CUBEMONO_GENERATED}/cubemono_commit.h
                          -P ${PROJECT_SOURCE_DIR}/cmake/write_commit.cmake
                  BYPRODUCTS ${CUBEMONO_GENERATED}/cubemono_commit.h
                  COMMENT "the git commit cubemono records")
cubemono_module(version SOURCES ${L}/core/version.cpp DEPS cubemono::core)
target_include_directories(cubemono_version PRIVATE ${CUBEMONO_GENERATED})
target_compile_definitions(cubemono_version PRIVATE CUBEMONO_VERSION="${PROJECT_VERSION}")
add_dependencies(cubemono_version cubemono_commit_stamp)
# core: all-or-nothing, locked multi-file writes (POSIX and Linux calls only).
cubemono_module(folder_write SOURCES ${L}/core/folder_write.cpp DEPS cubemono::core)

# exact: rationals, Q(sqrt2), Q(zeta8), Q(zeta_N), quaternions, matrices (GMP).
cubemono_module(exact SOURCES ${L}/exact/rational.cpp ${L}/exact/qsqrt2.cpp ${L}/exact/cyclotomic8.cpp ${L}/exact/cyclotomic.cpp
                DEPS PkgConfig::GMPXX FLINT::FLINT cubemono::core)

# ball: rigorous enclosures in ball arithmetic (Arb): exact lattice operators as balls, Sylvester's
# count by a ball LDL^H, Kahan and Davis-Kahan bounds of approximate eigenspaces, the proof of a
# level. Used by the generator's proofs and by the independent checker alike (the trusted kernel).
cubemono_module(ball SOURCES ${L}/ball/arb.cpp ${L}/ball/hermitian.cpp ${L}/ball/inertia.cpp ${L}/ball/subspace.cpp
                ${L}/ball/level_proof.cpp DEPS cubemono::exact Arb::Arb Eigen3::Eigen)

# group: the finite groups O and 2O (and 2T, 2I as quaternion groups so far), their character
# tables, representations, branching.
cubemono_module(group SOURCES ${L}/group/finite_group.cpp ${L}/group/cube_groups.cpp ${L}/group/polyhedral_groups.cpp DEPS cubemono::exact)
cubemono_module(character_table SOURCES ${L}/group/character_table.cpp ${L}/group/polyhedral_characters.cpp DEPS cubemono::group)
cubemono_module(representation SOURCES ${L}/group/representation.cpp ${L}/group/polyhedral_representation.cpp DEPS cubemono::character_table)
cubemono_module(branching SOURCES ${L}/group/branching.cpp ${L}/group/polyhedral_verification.cpp ${L}/group/restriction.cpp DEPS cubemono::character_table)

# lattice: the cube-surface lattice, its exact gauge field, the gauge-modified rotations, H.
cubemono_module(cube_lattice SOURCES ${L}/lattice/cube_lattice.cpp DEPS cubemono::exact)
cubemono_module(gauge_field SOURCES ${L}/lattice/gauge_field.cpp DEPS cubemono::cube_lattice)
cubemono_module(gauge_rotation SOURCES ${L}/lattice/gauge_rotation.cpp DEPS cubemono::gauge_field cubemono::group)
cubemono_module(hamiltonian SOURCES ${L}/lattice/hamiltonian.cpp DEPS cubemono::gauge_rotation Eigen3::Eigen)
cubemono_module(lattice_checks SOURCES ${L}/lattice/lattice_checks.cpp DEPS cubemono::gauge_rotation)
cubemono_module(ball_operators SOURCES ${L}/lattice/ball_operators.cpp DEPS cubemono::hamiltonian cubemono::ball)

# numeric: the certified sparse eigensolver and the parallel loop (Eigen and threads only).
cubemono_header_module(parallel DEPS Threads::Threads)
cubemono_module(eigensolver SOURCES ${L}/numeric/lanczos.cpp ${L}/numeric/supernodal_ldlt.cpp ${L}/numeric/inertia.cpp
                ${L}/numeric/sector_solver.cpp ${L}/numeric/multiplet_span.cpp ${L}/numeric/memory_estimate.cpp ${L}/numeric/dense_eigenvalues.cpp DEPS Eigen3::Eigen cubemono::parallel)
# Complex division by Smith's method inline (GCC's -fcx-fortran-rules) instead of the C99 library
# routine, which spends most of its time recovering infinities and NaNs that the LDL^T solves of
# the eigensolver never produce. Only this module: the flag changes how complex quotients round,
# and nothing else needs the speed.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(cubemono_eigensolver PRIVATE -fcx-fortran-rules)
endif()
# The SLEPc backend (numeric/slepc_backend.h): a plug-in (a shared module) that the command line
# opens with dlopen only for --backend slepc, so that no other run loads PETSc, MPI and their
# BLAS (linked in, they cost every process 50 ms at start and a BLAS thread pool spinning
# beside the solver's threads). Its cubemono symbols resolve against the executable (which exports
# them); it is not part of the installed CMake package (whose users would need the same PETSc
# build to link it), but is installed beside the executable's libraries.
if(CUBEMONO_HAVE_SLEPC)
  add_library(cubemono_slepc_backend MODULE ${L}/numeric/slepc_backend.cpp)
  set_target_properties(cubemono_slepc_backend PROPERTIES OUTPUT_NAME cubemono_slepc
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/cubemono)
  target_include_directories(cubemono_slepc_backend PRIVATE ${PROJECT_SOURCE_DIR}/src ${CUBEMONO_DMUMPS_INCLUDE})
  target_link_libraries(cubemono_slepc_backend PRIVATE Eigen3::Eigen PkgConfig::SLEPC MPI::MPI_CXX ${CUBEMONO_DMUMPS} ${CUBEMONO_MUMPS_COMMON})
  install(TARGETS cubemono_slepc_backend LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/cubemono)
endif()
cubemono_module(extrapolation SOURCES ${L}/numeric/extrapolation.cpp DEPS Eigen3::Eigen)

# surface: the Platonic solids beyond the cube's lattice: exact polyhedra, triangle meshes, the
# tree/co-tree gauge field, the cotangent Laplacian, the gauge-modified rotations of 2T, 2O, 2I.
cubemono_module(surface SOURCES ${L}/surface/polyhedron.cpp ${L}/surface/surface_mesh.cpp ${L}/surface/surface_gauge_field.cpp
                ${L}/surface/surface_group.cpp ${L}/surface/surface_rotation.cpp ${L}/surface/surface_hamiltonian.cpp
                ${L}/surface/tetrahedron_spectrum.cpp ${L}/surface/surface_ball_operators.cpp
                ${L}/surface/surface_lattice_checks.cpp DEPS cubemono::group cubemono::hamiltonian cubemono::ball)

# spectrum: symmetry sectors, manifolds and their labels, the high-precision cross-check.
cubemono_module(spectrum SOURCES ${L}/spectrum/sectors.cpp ${L}/spectrum/irrep_sectors.cpp ${L}/spectrum/labels.cpp ${L}/spectrum/spectrum.cpp
                ${L}/spectrum/surface_sectors.cpp
                ${L}/spectrum/surface_spectrum.cpp
                DEPS cubemono::branching cubemono::eigensolver cubemono::gauge_rotation cubemono::surface
                     cubemono::hamiltonian cubemono::character_table)
cubemono_module(c4_eigenbasis SOURCES ${L}/spectrum/c4_eigenbasis.cpp DEPS cubemono::hamiltonian cubemono::gauge_rotation)
cubemono_module(cross_check SOURCES ${L}/spectrum/cross_check.cpp DEPS cubemono::spectrum PkgConfig::MPFR)

# analysis: the oracle for other solvers, corner states, the butterfly, the lowest Landau level.
cubemono_module(oracle SOURCES ${L}/analysis/oracle.cpp DEPS cubemono::spectrum)
cubemono_module(claims SOURCES ${L}/analysis/claims.cpp DEPS cubemono::oracle cubemono::branching)
cubemono_module(corner_states SOURCES ${L}/analysis/corner_states.cpp DEPS cubemono::spectrum)
cubemono_module(butterfly SOURCES ${L}/analysis/butterfly.cpp DEPS cubemono::spectrum)
cubemono_module(lowest_landau_level SOURCES ${L}/analysis/lowest_landau_level.cpp
                DEPS cubemono::cross_check cubemono::branching cubemono::ball_operators)
cubemono_module(surface_landau_level SOURCES ${L}/analysis/surface_landau_level.cpp DEPS cubemono::spectrum cubemono::lowest_landau_level)
cubemono_module(shards SOURCES ${L}/analysis/shards.cpp)
cubemono_module(continuum SOURCES ${L}/analysis/continuum.cpp DEPS cubemono::shards cubemono::spectrum cubemono::extrapolation cubemono::branching)
# The computations behind the figures (output/figure_data renders them).
cubemono_module(figure_studies SOURCES ${L}/analysis/figure_studies.cpp
                DEPS cubemono::butterfly cubemono::corner_states cubemono::continuum cubemono::branching cubemono::c4_eigenbasis)
cubemono_module(surface_figure_studies SOURCES ${L}/analysis/surface_figure_studies.cpp
                DEPS cubemono::figure_studies cubemono::corner_states cubemono::spectrum cubemono::c4_eigenbasis cubemono::ball)

# certify: the independent checker of certificates, and nothing else.
# The checker links only the exact layer, the ball kernel and the JSON reader: it cannot call the code it
# re-checks (it builds its own lattice, gauge field, rotations and eigenvectors: certify/independent_*).
cubemono_module(checker SOURCES ${L}/certify/check_certificate.cpp ${L}/certify/checker_support.cpp
                ${L}/certify/json_schema.cpp ${L}/certify/certificate_schemas.cpp
                ${L}/certify/check_cube_groups.cpp ${L}/certify/check_representations.cpp ${L}/certify/check_branching.cpp ${L}/certify/check_polyhedral.cpp
                ${L}/certify/check_periodicity.cpp ${L}/certify/check_lattice.cpp ${L}/certify/check_names.cpp
                ${L}/certify/independent_lattice.cpp ${L}/certify/independent_eigenvectors.cpp ${L}/certify/check_lowest_landau_level.cpp
                DEPS cubemono::exact cubemono::core cubemono::ball nlohmann_json::nlohmann_json)
# proofs: the certificates' generators, from the main code path (the checker above re-checks them).
cubemono_module(certificates SOURCES ${L}/proofs/certificates.cpp ${L}/proofs/polyhedral_certificates.cpp
                DEPS cubemono::checker cubemono::representation cubemono::branching cubemono::gauge_rotation cubemono::version)
# The lowest Landau levels' certificates (re-proved by the checker above).
cubemono_module(lll_certificates SOURCES ${L}/proofs/lll_certificates.cpp DEPS cubemono::lowest_landau_level cubemono::certificates nlohmann_json::nlohmann_json)

# io: the file formats users hand to cubemono, read strictly and within stated sizes (one bounded
# reader under all of them), and the .npy writer: claims, eigenvalue lists, certificates, .npy.
cubemono_module(io SOURCES ${L}/io/npy.cpp ${L}/io/claims_file.cpp ${L}/io/eigenvalue_file.cpp ${L}/io/certificate_file.cpp ${L}/io/shard_file.cpp
                DEPS cubemono::claims cubemono::checker cubemono::hamiltonian cubemono::butterfly cubemono::continuum Eigen3::Eigen nlohmann_json::nlohmann_json)

# output: every text, JSON, CSV and LaTeX rendering. `report` holds those of the exact results, the
# spectrum and verify-branching (what the quick start's main job needs, so that it builds alone);
# `output` the rest.
cubemono_module(report SOURCES ${L}/output/format.cpp ${L}/output/checks_report.cpp ${L}/output/spectrum_report.cpp
                ${L}/output/cross_check_report.cpp ${L}/output/report.cpp ${L}/output/latex.cpp ${L}/output/latex_polyhedral.cpp
                ${L}/output/surface_report.cpp
                DEPS cubemono::branching cubemono::spectrum cubemono::cross_check cubemono::lowest_landau_level cubemono::surface_landau_level
                     cubemono::surface_figure_studies cubemono::version nlohmann_json::nlohmann_json)
cubemono_module(output SOURCES ${L}/output/lattice_export.cpp ${L}/output/surface_export.cpp ${L}/output/analysis_report.cpp ${L}/output/lattice_report.cpp ${L}/output/command_reports.cpp
                ${L}/output/vectors_export.cpp ${L}/output/continuum_report.cpp ${L}/output/shard_report.cpp
                ${L}/output/figure_data.cpp
                DEPS cubemono::report cubemono::branching cubemono::spectrum cubemono::cross_check cubemono::lattice_checks cubemono::oracle cubemono::claims cubemono::c4_eigenbasis
                     cubemono::corner_states cubemono::butterfly cubemono::lowest_landau_level cubemono::continuum cubemono::shards cubemono::figure_studies cubemono::surface_figure_studies cubemono::io
                     nlohmann_json::nlohmann_json)

# The umbrella target cubemono::cubemono, every module.
get_property(modules GLOBAL PROPERTY CUBEMONO_MODULES)
add_library(cubemono_all INTERFACE)
add_library(cubemono::cubemono ALIAS cubemono_all)
target_link_libraries(cubemono_all INTERFACE ${modules})
set_target_properties(cubemono_all PROPERTIES EXPORT_NAME cubemono)
# (Each module carries -march=native of a native build itself, see cubemono_module.)
install(TARGETS cubemono_all EXPORT cubemonoTargets)

# The public headers (the eigensolver's shift_invert.h and supernodal_ldlt.h, and the checker's checker_support.h are
# internal to their modules and stay out, as does the SLEPc backend's, which is not installed).
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cubemono DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h" PATTERN "shift_invert.h" EXCLUDE PATTERN "supernodal_ldlt.h" EXCLUDE PATTERN "checker_support.h" EXCLUDE
        PATTERN "slepc_backend.h" EXCLUDE)

# The package: exported targets, a configuration that finds the dependencies again, and a version
# file (same major version is compatible).
include(CMakePackageConfigHelpers)
set(CUBEMONO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cubemono)
install(EXPORT cubemonoTargets NAMESPACE cubemono:: DESTINATION ${CUBEMONO_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cubemonoConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/cubemonoConfig.cmake INSTALL_DESTINATION ${CUBEMONO_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cubemonoConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cubemonoConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cubemonoConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/cmake/FindArb.cmake DESTINATION ${CUBEMONO_CMAKE_DIR})
