add_executable(wcsph wcsph.cpp)
target_link_libraries(wcsph PRIVATE marea marea_warnings CLI11::CLI11)
