target_sources(marea PRIVATE InitialConditions.cpp ParticleSetIO.cpp)
