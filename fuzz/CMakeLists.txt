# libFuzzer targets over the scene-language front end, built with clang and
# -fsanitize=fuzzer,address,undefined. A project of its own, so that only the parser library and
# the fuzzers are compiled (the main build does not need clang):
#   CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
# fuzz/fuzz.py builds it and runs the parser fuzzer over the seed corpus.
cmake_minimum_required(VERSION 3.22)
project(pencil_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Without a build type: -O1 with line tables, quick to compile and enough for the sanitizers'
# stack traces.
if(NOT CMAKE_BUILD_TYPE)
  add_compile_options(-O1 -gline-tables-only)
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang's libFuzzer: configure with CXX=clang++")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Every object, the parser's included, is instrumented for coverage and checked by the
# sanitizers; UBSan findings abort, so the fuzzer sees them as crashes.
set(PENCIL_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-Wall -Wextra -fsanitize=fuzzer-no-link ${PENCIL_SANITIZE})
add_link_options(${PENCIL_SANITIZE})

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../parser ${CMAKE_CURRENT_BINARY_DIR}/parser)

add_executable(parser_fuzzer ParserFuzzer.cpp)
target_link_libraries(parser_fuzzer PRIVATE pencil_parser)
target_link_options(parser_fuzzer PRIVATE -fsanitize=fuzzer)

add_executable(tokenizer_fuzzer TokenizerFuzzer.cpp)
target_link_libraries(tokenizer_fuzzer PRIVATE pencil_parser)
target_include_directories(tokenizer_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../parser/src)
target_link_options(tokenizer_fuzzer PRIVATE -fsanitize=fuzzer)
