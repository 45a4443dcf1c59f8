add_executable(genParticles genParticles.cpp)
target_link_libraries(genParticles PRIVATE marea marea_warnings CLI11::CLI11)
