# Not a test: times writing one 1M-particle 2D time directory (vtp + state.h5).
add_executable(benchmarkOutput benchmarkOutput.cpp)
target_link_libraries(benchmarkOutput PRIVATE marea marea_warnings CLI11::CLI11)
