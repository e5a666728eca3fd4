add_library(pencil_tracer
  src/ErrorBudget.cpp
  src/CameraRay.cpp
  src/Departure.cpp
  src/ExactTracer.cpp
  src/Fog.cpp
  src/GlyphShape.cpp
  src/Noise.cpp
  src/NormalPattern.cpp
  src/Pattern.cpp
  src/ParaxialHit.cpp
  src/PencilTracer.cpp
  src/PencilVolume.cpp
  src/Polynomial.cpp
  src/Primitive.cpp
  src/Quadric.cpp
  src/RayReach.cpp
  src/Render.cpp
  src/SceneGeometry.cpp
  src/ShadingBound.cpp
  src/LinearLighting.cpp
  src/SystemMatrix.cpp
)
target_include_directories(pencil_tracer PUBLIC include PRIVATE src)
target_link_libraries(pencil_tracer PUBLIC pencil_parser Eigen3::Eigen PRIVATE TBB::tbb)
