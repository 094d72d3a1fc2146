# find_package(cubemono QUIET) must fail cleanly (cubemono_FOUND false, configuration goes on)
# when a component does not exist or a dependency is missing; the test then reads the summary.
cmake_minimum_required(VERSION 3.16)
project(quiet_consumer LANGUAGES CXX)
find_package(cubemono QUIET COMPONENTS ${WANTED})
message(STATUS "cubemono_FOUND=${cubemono_FOUND}")
