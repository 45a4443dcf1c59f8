# One library, split by concern into modules (ARCHITECTURE.md section 3). Each module
# lists its own sources; headers are included as "module/File.hpp" from this folder.
add_library(marea STATIC)
target_include_directories(marea PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(marea
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp fmt::fmt
  PRIVATE marea_warnings muparser::muparser gmsh::gmsh
          ${VTK_LIBRARIES} HDF5::HDF5 ${HDF5_CXX_LIBRARIES})
target_include_directories(marea PRIVATE ${HDF5_INCLUDE_DIRS})

foreach(module core io geometry particles neighbours sph time functionObjects)
  add_subdirectory(${module})
endforeach()
