cmake_minimum_required(VERSION 3.16)
project(cubemono VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Tests, benchmarks and examples only when cubemono is the project being built, not when another
# project adds it with add_subdirectory or FetchContent.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(CUBEMONO_TOP_LEVEL ON)
else()
  set(CUBEMONO_TOP_LEVEL OFF)
endif()
option(CUBEMONO_BUILD_TESTS "Build the Catch2 test suite" ${CUBEMONO_TOP_LEVEL})
option(CUBEMONO_BUILD_BENCH "Build the benchmarks in bench/" ${CUBEMONO_TOP_LEVEL})
option(CUBEMONO_BUILD_PYTHON "Build the Python module (pybind11) into build/python" ON)
option(CUBEMONO_BUILD_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; see tools/test-builds.sh fuzz)" OFF)
# The static libraries also go into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(FeatureSummary)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
# CLI11 (Debian libcli11-dev) parses the command lines: each option is declared once, with its range,
# choices and exclusions, and the help is generated from the same declarations.
find_package(CLI11 2 REQUIRED CONFIG)
# Arb (Debian libflint-arb-dev): ball arithmetic, for the rigorous enclosures of src/cubemono/ball/.
# Interval arithmetic on MPFR written by hand would be the alternative; Arb's balls (midpoint and
# radius, the radius an upper bound kept in fast fixed precision) are what its authors built it
# for, with sin and cos of rational multiples of pi enclosed directly (arb_sin_cos_pi_fmpq).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Arb REQUIRED)
# SLEPc/PETSc with complex scalars (Debian libslepc-complex3.18-dev, which brings PETSc, MUMPS and
# OpenMPI) for `spectrum --backend slepc` over MPI ranks: SLEPc's Krylov-Schur and MUMPS's
# distributed LU are what a sector too large for one machine needs, and writing a distributed
# factorization by hand is not a reasonable alternative. AUTO: built when pkg-config finds it.
set(CUBEMONO_SLEPC AUTO CACHE STRING "SLEPc backend: AUTO (when found), ON (required) or OFF")
set_property(CACHE CUBEMONO_SLEPC PROPERTY STRINGS AUTO ON OFF)
set(CUBEMONO_HAVE_SLEPC OFF)
if(NOT CUBEMONO_SLEPC STREQUAL "OFF")
  if(CUBEMONO_SLEPC STREQUAL "ON")
    pkg_check_modules(SLEPC REQUIRED IMPORTED_TARGET slepc)
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    pkg_check_modules(SLEPC QUIET IMPORTED_TARGET slepc)
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  # Only the complex build: H is complex Hermitian.
  # The real MUMPS (libmumps-dev, which PETSc's package brings) for Sylvester's count.
  find_library(CUBEMONO_DMUMPS dmumps)
  find_library(CUBEMONO_MUMPS_COMMON mumps_common)
  find_path(CUBEMONO_DMUMPS_INCLUDE dmumps_c.h)
  if(SLEPC_FOUND AND MPI_CXX_FOUND AND SLEPC_LIBRARIES MATCHES "complex" AND CUBEMONO_DMUMPS AND CUBEMONO_MUMPS_COMMON AND CUBEMONO_DMUMPS_INCLUDE)
    set(CUBEMONO_HAVE_SLEPC ON)
  elseif(CUBEMONO_SLEPC STREQUAL "ON")
    message(FATAL_ERROR "CUBEMONO_SLEPC=ON: SLEPc with complex scalars, MPI and MUMPS are needed (libslepc-complex3.18-dev, libmumps-dev)")
  endif()
endif()
add_feature_info(slepc CUBEMONO_HAVE_SLEPC "spectrum --backend slepc (SLEPc/PETSc with MUMPS, over MPI)")

add_compile_options(-Wall -Wextra)
# Every build is warning-free; .ci/run turns warnings into errors so that it stays so.
option(CUBEMONO_WERROR "Treat compiler warnings as errors (on in .ci/run)" OFF)
if(CUBEMONO_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen's
# vectorized kernels are instantiated with -march=native; the warning is about GCC's headers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()
# cubemono is always built from source on the machine that runs it, so the dense kernels of the
# eigensolver (Eigen's complex GEMM) may use the host's vector units; turn off for portable binaries.
option(CUBEMONO_NATIVE "Optimize for the build machine (-march=native)" ON)
add_feature_info(native CUBEMONO_NATIVE "-march=native (off for portable binaries)")
add_feature_info(tests CUBEMONO_BUILD_TESTS "the Catch2 suite, the examples and the package test")
add_feature_info(python CUBEMONO_BUILD_PYTHON "the Python module in build/python")
if(CUBEMONO_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native CUBEMONO_HAS_MARCH_NATIVE)
  if(CUBEMONO_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

# Unity builds: each target's files compiled a batch at a time, so that the headers every file
# includes (Eigen, Boost, GMP's C++ layer, Catch) are parsed, and their common templates
# instantiated and optimized, once per batch rather than once per file. Measured on the 2-core
# machine with Ninja: the whole default build took 685 s file by file and 312 s in batches (one after the other, the same load).
# A file that compiles only after an earlier file of its batch has included what it needs shows
# only with the option off; CI builds with it on (a build file by file cost CI two more minutes).
option(CUBEMONO_UNITY_BUILD "Compile each target's files in batches (CMake's unity build)" ON)
add_feature_info(unity CUBEMONO_UNITY_BUILD "unity build, 16 files a batch")
if(CUBEMONO_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()

# The install directories for every folder (src/ installs the libraries and headers, tools/ the
# executables and the plotting script): included here so that none of them sees them empty.
include(GNUInstallDirs)
add_subdirectory(src)
add_subdirectory(tools)
if(CUBEMONO_BUILD_PYTHON)
  # Debian's python3 (the interpreter that python3-scipy, python3-numpy and python3-pytest serve),
  # not whatever python3 comes first on PATH.
  if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  add_subdirectory(python)
endif()
if(CUBEMONO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CUBEMONO_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(CUBEMONO_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()

feature_summary(WHAT PACKAGES_FOUND PACKAGES_NOT_FOUND ENABLED_FEATURES DISABLED_FEATURES)
