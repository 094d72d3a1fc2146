# Thin executables over the library; all land in build/bin/.
add_executable(cubemono cubemono.cpp)
target_link_libraries(cubemono PRIVATE CLI11::CLI11 cubemono::certificates cubemono::lattice_checks cubemono::output cubemono::spectrum cubemono::cross_check cubemono::oracle cubemono::corner_states cubemono::butterfly cubemono::lowest_landau_level cubemono::lll_certificates cubemono::lll_recheck)
add_executable(verify-branching verify_branching.cpp)
target_link_libraries(verify-branching PRIVATE CLI11::CLI11 cubemono::output cubemono::lowest_landau_level)
install(TARGETS cubemono verify-branching RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
