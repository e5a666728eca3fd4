# Unit tests (Catch2) and scene-level tests, all run through ctest.
include(Catch)

add_executable(unit_tests
  unit/main.cpp
  unit/LexerTest.cpp
  unit/ExpressionTest.cpp
  unit/DirectiveTest.cpp
  unit/SceneItemTest.cpp
  unit/TransformTest.cpp
  unit/ErrorTest.cpp
  unit/QuadricTest.cpp
  unit/PolynomialTest.cpp
  unit/TracerTest.cpp
  unit/SystemMatrixTest.cpp
  unit/PencilTest.cpp
  unit/LinearLightingTest.cpp
  unit/CompareTest.cpp
  unit/TrueTypeFontTest.cpp
)
target_link_libraries(unit_tests PRIVATE pencil_parser pencil_tracer pencil_compare Catch2::Catch2 TBB::tbb)
# White-box tests of the lexer use the parser's private headers.
target_include_directories(unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/parser/src ${PROJECT_SOURCE_DIR}/tracer/src)
catch_discover_tests(unit_tests TEST_PREFIX "unit: " PROPERTIES LABELS unit)

# Debian's interpreter (it has matplotlib from the setup), not a user's pyenv shim.
find_program(SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SYSTEM_PYTHON3)
  set(SYSTEM_PYTHON3 ${Python3_EXECUTABLE})
endif()

add_test(NAME "golden: scenes/tests"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.py
                 --pencil $<TARGET_FILE:pencil> --dir ${PROJECT_SOURCE_DIR}/scenes/tests)
set_tests_properties("golden: scenes/tests" PROPERTIES LABELS golden)

add_test(NAME "includes: standard include files"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_includes.py --pencil $<TARGET_FILE:pencil>)
set_tests_properties("includes: standard include files" PROPERTIES LABELS scenes)

add_test(NAME "distribution: supported POV-Ray example scenes parse"
         COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/distribution.py check
                 --pencil $<TARGET_FILE:pencil> --list ${PROJECT_SOURCE_DIR}/scenes/distribution.txt)
set_tests_properties("distribution: supported POV-Ray example scenes parse" PROPERTIES LABELS scenes)

add_test(NAME "cli: pencil parse on the default scene"
         COMMAND $<TARGET_FILE:pencil> parse ${PROJECT_SOURCE_DIR}/scenes/default.pov --json)
set_tests_properties("cli: pencil parse on the default scene" PROPERTIES LABELS cli)

add_test(NAME "cli: pencil render's pencil-mode options, and bad values refused"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_render_cli.py --pencil $<TARGET_FILE:pencil>)
set_tests_properties("cli: pencil render's pencil-mode options, and bad values refused" PROPERTIES LABELS cli)

add_test(NAME "reference: pencil reference runs POV-Ray deterministically and caches"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_reference.py --pencil $<TARGET_FILE:pencil>)
set_tests_properties("reference: pencil reference runs POV-Ray deterministically and caches" PROPERTIES LABELS reference)

add_test(NAME "robustness: every fuzzer finding ends cleanly"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_robustness.py --pencil $<TARGET_FILE:pencil>)
set_tests_properties("robustness: every fuzzer finding ends cleanly" PROPERTIES LABELS robustness)

add_test(NAME "render: scenes/render agree with POV-Ray 3.7"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/render/run_render_golden.py --pencil $<TARGET_FILE:pencil>
                 --dir ${PROJECT_SOURCE_DIR}/scenes/render)
set_tests_properties("render: scenes/render agree with POV-Ray 3.7" PROPERTIES LABELS render)

# Independent oracles for the exact curvature of quadrics: CGAL's jet fitting and discrete
# curvature on an OpenMesh tessellation. CGAL is slow to compile, so it stays in this target.
add_executable(curvature_oracle_tests
  unit/main.cpp
  unit/CurvatureOracleTest.cpp
)
target_link_libraries(curvature_oracle_tests PRIVATE pencil_tracer CGAL::CGAL OpenMeshCore Catch2::Catch2)
target_include_directories(curvature_oracle_tests PRIVATE ${PROJECT_SOURCE_DIR}/tracer/src)
catch_discover_tests(curvature_oracle_tests TEST_PREFIX "oracle: " PROPERTIES LABELS oracle)

add_test(NAME "animation: frames match POV-Ray and split jobs are bit-identical"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_animation.py --pencil $<TARGET_FILE:pencil>)
set_tests_properties("animation: frames match POV-Ray and split jobs are bit-identical" PROPERTIES LABELS animation)

add_test(NAME "regions: parts rendered separately assemble bit-identically"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_regions.py --pencil $<TARGET_FILE:pencil>)
set_tests_properties("regions: parts rendered separately assemble bit-identically" PROPERTIES LABELS regions)

add_test(NAME "pencil: every pixel within its predicted bound of exact tracing; no worse than exact against POV-Ray"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/render/check_pencil_bound.py --pencil $<TARGET_FILE:pencil>
                 --sizes 96x72,200x150)
set_tests_properties("pencil: every pixel within its predicted bound of exact tracing; no worse than exact against POV-Ray"
                     PROPERTIES LABELS pencil)

add_test(NAME "render: renderable scenes/tests agree with POV-Ray 3.7"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/render/run_render_golden.py --pencil $<TARGET_FILE:pencil>
                 --dir ${PROJECT_SOURCE_DIR}/scenes/tests --renderable-only)
set_tests_properties("render: renderable scenes/tests agree with POV-Ray 3.7" PROPERTIES LABELS render)

# Numerical stress suite: double results against a 512-bit MPFR oracle (CGAL::Gmpfr), and
# renders with extreme values that must stay finite.
find_library(STRESS_GMP_LIBRARY gmp)
find_library(STRESS_MPFR_LIBRARY mpfr)
add_executable(stress_tests
  unit/main.cpp
  stress/StressTest.cpp
  stress/CausticTest.cpp
)
target_link_libraries(stress_tests PRIVATE pencil_parser pencil_tracer CGAL::CGAL Catch2::Catch2)
if(STRESS_MPFR_LIBRARY AND STRESS_GMP_LIBRARY)
  target_link_libraries(stress_tests PRIVATE ${STRESS_MPFR_LIBRARY} ${STRESS_GMP_LIBRARY})
endif()
target_include_directories(stress_tests PRIVATE ${PROJECT_SOURCE_DIR}/tracer/src ${PROJECT_SOURCE_DIR}/parser/src
                           ${PROJECT_SOURCE_DIR}/tests/unit)
catch_discover_tests(stress_tests TEST_PREFIX "stress: " PROPERTIES LABELS stress)
add_test(NAME "stress: scenes/stress from the shell: pencil mode's fallback counted, every pixel within its bound"
         COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/stress/check_fallback.py --pencil $<TARGET_FILE:pencil>)
set_tests_properties("stress: scenes/stress from the shell: pencil mode's fallback counted, every pixel within its bound"
                     PROPERTIES LABELS stress)

# A minute of libFuzzer over the parser (ASan + UBSan): fuzz.py configures a clang build folder
# of its own (only the parser library and the fuzzer) and fails on any finding.
add_test(NAME "fuzz: a minute of libFuzzer over the parser finds nothing"
         COMMAND ${SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/fuzz/fuzz.py --seconds 60
                 --build-dir ${CMAKE_BINARY_DIR}/fuzz-clang)
set_tests_properties("fuzz: a minute of libFuzzer over the parser finds nothing" PROPERTIES LABELS fuzz TIMEOUT 900)
