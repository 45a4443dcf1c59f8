marea_module(formulation STATIC)
target_sources(marea_formulation PRIVATE InitialConditions.cpp SchemeModels.cpp Formulation.cpp)
target_link_libraries(marea_formulation PUBLIC marea_case marea_sph marea_particles fmt::fmt)
