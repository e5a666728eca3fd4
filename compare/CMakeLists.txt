add_library(pencil_compare src/ColourEncoding.cpp)
target_include_directories(pencil_compare PUBLIC include PRIVATE src)
