target_sources(marea PRIVATE Simulation.cpp)
