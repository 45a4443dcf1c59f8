add_executable(checkCase checkCase.cpp SolverChecks.cpp)
target_link_libraries(checkCase PRIVATE marea marea_warnings CLI11::CLI11)
