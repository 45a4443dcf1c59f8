add_executable(postProcess postProcess.cpp)
target_link_libraries(postProcess PRIVATE marea marea_warnings CLI11::CLI11 fmt::fmt)
