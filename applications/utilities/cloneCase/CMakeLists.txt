add_executable(cloneCase cloneCase.cpp)
target_link_libraries(cloneCase PRIVATE marea marea_warnings CLI11::CLI11)
