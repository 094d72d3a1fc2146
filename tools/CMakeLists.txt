# Thin executables over the library; all land in build/bin/.
add_executable(cubemono cubemono.cpp)
target_link_libraries(cubemono PRIVATE cubemono::certificate cubemono::latex cubemono::report cubemono::lattice_export cubemono::spectrum cubemono::cross_check cubemono::oracle cubemono::corner_states cubemono::butterfly)
add_executable(verify-branching verify_branching.cpp)
target_link_libraries(verify-branching PRIVATE cubemono::latex cubemono::report)
