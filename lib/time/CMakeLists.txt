marea_module(time STATIC)
target_sources(marea_time PRIVATE Simulation.cpp RunTime.cpp RunHeader.cpp StartTime.cpp TimeStepControl.cpp
  StopSignals.cpp ControlDictWatcher.cpp)
target_link_libraries(marea_time PUBLIC marea_parallel marea_formulation marea_functionObjects marea_formats
  marea_particles marea_neighbours marea_sph marea_case fmt::fmt)
