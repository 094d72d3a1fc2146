# A project of its own that uses an installed cubemono as a test oracle:
#   cmake -S examples/oracle_consumer -B consumer -DCMAKE_PREFIX_PATH=<cubemono's prefix>
cmake_minimum_required(VERSION 3.16)
project(oracle_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cubemono 0.1 REQUIRED)
add_executable(oracle_consumer main.cpp)
target_link_libraries(oracle_consumer PRIVATE cubemono::cubemono)
