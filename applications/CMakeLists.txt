foreach(app solvers/wcsph utilities/genParticles utilities/benchmarkOutput utilities/benchmark
            utilities/listTimes utilities/cloneCase utilities/checkCase utilities/mareaDictionary
            utilities/postProcess utilities/decomposeCase)
  add_subdirectory(${app})
endforeach()
