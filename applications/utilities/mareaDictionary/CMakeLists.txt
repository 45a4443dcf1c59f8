add_executable(mareaDictionary mareaDictionary.cpp)
target_link_libraries(mareaDictionary PRIVATE marea_case marea_warnings CLI11::CLI11 fmt::fmt)
