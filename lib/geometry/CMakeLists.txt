target_sources(marea PRIVATE
  GmshSession.cpp
  GmshModel.cpp
  GmshInside.cpp
  PointMerger.cpp
  AnalyticShape.cpp
  CurveSampling.cpp
  SurfaceOutline.cpp
  FluidFill.cpp
  WallParticles.cpp
  ParticleGenerator.cpp
)
