add_library(pencil_compare src/ColourEncoding.cpp src/Reference.cpp)
target_include_directories(pencil_compare PUBLIC include PRIVATE src)
