add_library(pencil_tracer src/Quadric.cpp)
target_include_directories(pencil_tracer PUBLIC include PRIVATE src)
target_link_libraries(pencil_tracer PUBLIC pencil_parser Eigen3::Eigen)
