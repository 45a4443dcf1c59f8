add_executable(decomposeCase decomposeCase.cpp)
target_link_libraries(decomposeCase PRIVATE marea marea_warnings CLI11::CLI11)
