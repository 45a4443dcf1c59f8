marea_module(case STATIC)
target_sources(marea_case PRIVATE
  Dictionary.cpp
  ControlDict.cpp
  SphSchemes.cpp
  PhysicalProperties.cpp
  InitialFields.cpp
  CaseSetup.cpp
  ParticleDict.cpp
  CommandLine.cpp
)
target_link_libraries(marea_case PUBLIC marea_core yaml-cpp PRIVATE fmt::fmt)
