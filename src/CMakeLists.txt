# One static library per module; dependencies run one way:
# exact -> group -> character_table -> representation, branching -> latex, certificate -> tools.
function(cubemono_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(cubemono_${name} STATIC ${ARG_SOURCES})
  add_library(cubemono::${name} ALIAS cubemono_${name})
  target_include_directories(cubemono_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(cubemono_${name} PUBLIC ${ARG_DEPS})
endfunction()

cubemono_module(exact SOURCES exact/rational.cpp exact/qsqrt2.cpp exact/cyclotomic8.cpp DEPS PkgConfig::GMPXX)
cubemono_module(group SOURCES group/finite_group.cpp group/cube_groups.cpp DEPS cubemono::exact)
cubemono_module(character_table SOURCES character_table/character_table.cpp DEPS cubemono::group)
cubemono_module(representation SOURCES representation/representation.cpp DEPS cubemono::character_table)
cubemono_module(branching SOURCES branching/branching.cpp DEPS cubemono::character_table)

cubemono_module(report SOURCES report/report.cpp DEPS cubemono::branching nlohmann_json::nlohmann_json)

cubemono_module(cube_lattice SOURCES cube_lattice/cube_lattice.cpp DEPS cubemono::exact nlohmann_json::nlohmann_json)
cubemono_module(gauge_field SOURCES gauge_field/gauge_field.cpp DEPS cubemono::cube_lattice)
cubemono_module(gauge_rotation SOURCES gauge_rotation/gauge_rotation.cpp DEPS cubemono::gauge_field cubemono::group)
cubemono_module(hamiltonian SOURCES hamiltonian/hamiltonian.cpp DEPS cubemono::gauge_field Eigen3::Eigen)
cubemono_module(lattice_export SOURCES lattice_export/lattice_export.cpp DEPS cubemono::hamiltonian cubemono::gauge_rotation nlohmann_json::nlohmann_json)
cubemono_module(certificate SOURCES certificate/make_certificate.cpp certificate/check_certificate.cpp DEPS cubemono::representation cubemono::branching cubemono::gauge_rotation nlohmann_json::nlohmann_json)
# Header-only: parallel_for over independent pieces of work.
add_library(cubemono_parallel INTERFACE)
add_library(cubemono::parallel ALIAS cubemono_parallel)
target_include_directories(cubemono_parallel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cubemono_parallel INTERFACE Threads::Threads)
cubemono_module(eigensolver SOURCES eigensolver/eigensolver.cpp DEPS Eigen3::Eigen cubemono::parallel)
cubemono_module(spectrum SOURCES spectrum/spectrum.cpp spectrum/spectrum_report.cpp DEPS nlohmann_json::nlohmann_json cubemono::branching cubemono::eigensolver cubemono::gauge_rotation cubemono::hamiltonian cubemono::character_table)
cubemono_module(projection SOURCES projection/projection.cpp DEPS cubemono::spectrum PkgConfig::MPFR)
cubemono_module(oracle SOURCES oracle/oracle.cpp DEPS cubemono::spectrum nlohmann_json::nlohmann_json)
cubemono_module(latex SOURCES latex/latex.cpp DEPS cubemono::branching cubemono::spectrum)
