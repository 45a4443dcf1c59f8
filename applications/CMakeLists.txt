foreach(app solvers/wcsph utilities/genParticles utilities/benchmarkOutput
            utilities/listTimes utilities/cloneCase utilities/checkCase)
  add_subdirectory(${app})
endforeach()
