marea_module(core STATIC)
target_sources(marea_core PRIVATE Expression.cpp TimeFunction.cpp InputError.cpp InstructionSet.cpp ThreadWaiting.cpp AvailableMemory.cpp ProcessCpuTime.cpp CoreLoad.cpp ThreadFollower.cpp)
target_link_libraries(marea_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE muparser::muparser fmt::fmt)
