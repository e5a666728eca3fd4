cmake_minimum_required(VERSION 3.22)
project(pencil VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

add_compile_options(-Wall -Wextra)

# CGAL ships its own FindEigen3/FindOpenMesh modules that shadow the packages'
# configs, so ask for the configs explicitly.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh CONFIG REQUIRED)
find_package(CGAL CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
# ISA-L's deflate for the PNG image data (Debian ships it with a pkg-config file, no CMake one).
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
find_package(TBB CONFIG REQUIRED)
find_package(Catch2 2.13 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(parser)
add_subdirectory(tracer)
add_subdirectory(compare)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
