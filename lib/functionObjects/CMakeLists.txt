marea_module(functionObjects STATIC)
target_sources(marea_functionObjects PRIVATE
  DatFile.cpp
  TabulatedFunctionObject.cpp
  FluidSelection.cpp
  FunctionObjects.cpp
  SurgeFront.cpp
  ColumnHeight.cpp
  Ellipse.cpp
  FieldStatistics.cpp
  SteadyState.cpp
  WindowChange.cpp
  Probes.cpp
  Points.cpp
  ShepardPressure.cpp
  WaterLevel.cpp
  WallPressure.cpp
  WallSurface.cpp
  WallForce.cpp
  WallSelection.cpp
  WallPenetration.cpp
)
target_link_libraries(marea_functionObjects PUBLIC marea_case marea_particles marea_neighbours marea_sph marea_parallel PRIVATE fmt::fmt)
