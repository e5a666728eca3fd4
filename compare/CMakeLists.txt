add_library(pencil_compare
  src/AtomicFile.cpp
  src/ColourEncoding.cpp
  src/ComparisonReport.cpp
  src/ExrFile.cpp
  src/Heatmap.cpp
  src/ImageComparison.cpp
  src/ImageIO.cpp
  src/PngFile.cpp
  src/Reference.cpp
)
target_include_directories(pencil_compare PUBLIC include PRIVATE src)
target_link_libraries(pencil_compare PRIVATE PNG::PNG PkgConfig::ISAL OpenEXR::OpenEXR Imath::Imath TBB::tbb)
