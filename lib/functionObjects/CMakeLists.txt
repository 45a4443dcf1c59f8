target_sources(marea PRIVATE
  DatFile.cpp
  TabulatedFunctionObject.cpp
  FluidSelection.cpp
  FunctionObjects.cpp
  SurgeFront.cpp
  ColumnHeight.cpp
  Ellipse.cpp
  FieldStatistics.cpp
  Probes.cpp
)
