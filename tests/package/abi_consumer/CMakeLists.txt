# A consumer that links single modules (COMPONENTS), not the umbrella target, and is built with
# default flags: the modules themselves must carry every flag that changes the ABI (Eigen's
# alignment under -march=native), or destroying a library-made dense Eigen object crashes here.
cmake_minimum_required(VERSION 3.16)
project(abi_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cubemono 0.1 REQUIRED COMPONENTS spectrum branching oracle claims cross_check lattice_checks)
add_executable(abi_consumer main.cpp)
target_link_libraries(abi_consumer PRIVATE cubemono::spectrum cubemono::branching cubemono::oracle cubemono::claims
                      cubemono::cross_check cubemono::lattice_checks)
