foreach(app solvers/wcsph utilities/genParticles utilities/benchmarkOutput utilities/benchmark
            utilities/listTimes utilities/cloneCase utilities/checkCase)
  add_subdirectory(${app})
endforeach()
