# Not a test: the dam break of tutorials/damBreak at given particle counts, timed (see
# docs/performance.md). CI runs it once at the smallest size (tests/integration).
add_executable(benchmark benchmark.cpp)
target_link_libraries(benchmark PRIVATE marea marea_warnings CLI11::CLI11)
