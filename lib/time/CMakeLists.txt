target_sources(marea PRIVATE Simulation.cpp StopSignals.cpp ControlDictWatcher.cpp)
