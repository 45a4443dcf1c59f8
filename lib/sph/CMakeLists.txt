marea_module(sph INTERFACE)
target_link_libraries(marea_sph INTERFACE marea_core marea_particles marea_neighbours fmt::fmt)
