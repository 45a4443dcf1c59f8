add_executable(listTimes listTimes.cpp)
target_link_libraries(listTimes PRIVATE marea marea_warnings CLI11::CLI11)
