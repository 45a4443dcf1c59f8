foreach(app solvers/wcsph utilities/genParticles utilities/benchmarkOutput)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt") # TEMP until all land
    add_subdirectory(${app})
  endif()
endforeach()
