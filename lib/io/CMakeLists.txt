target_sources(marea PRIVATE InputError.cpp Dictionary.cpp
  ControlDict.cpp
  SphSchemes.cpp
  PhysicalProperties.cpp
  InitialFields.cpp
  CaseSetup.cpp
  ParticlePreview.cpp
  VtpWriter.cpp
  PvdCollection.cpp
  TimeName.cpp
  StateFile.cpp
  TimeDirectoryWriter.cpp
  ParticleDict.cpp
  ParticleFile.cpp
  CommandLine.cpp
)
# VtpWriter deflates in parallel with zlib itself (the zlib VTK uses).
target_link_libraries(marea PRIVATE VTK::zlib)
