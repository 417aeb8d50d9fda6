find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests read: the shipped cases and the shared validation data (beside the checkout).
set(FROUDE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder with validation data")
set(test_defs FROUDE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" FROUDE_SHARED_DIR="${FROUDE_SHARED_DIR}")

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(froude_unit ${unit_sources})
target_link_libraries(froude_unit PRIVATE froude_lib GTest::gtest_main froude_warnings)
target_compile_definitions(froude_unit PRIVATE ${test_defs})
gtest_discover_tests(froude_unit PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

file(GLOB verification_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verification/*.cpp)
if(verification_sources)
  add_executable(froude_verification ${verification_sources})
  target_link_libraries(froude_verification PRIVATE froude_lib GTest::gtest_main froude_warnings)
  target_compile_definitions(froude_verification PRIVATE ${test_defs})
  gtest_discover_tests(froude_verification PROPERTIES LABELS verification TIMEOUT 1800 DISCOVERY_TIMEOUT 60)
endif()

# Whole flume runs of the test suite (label "flume", under 3 minutes each on 2 cores): the sanitizer
# build, 5-10x slower, leaves them out (scripts/test.sh); its unit tests still run the flume code paths.
file(GLOB flume_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flume/*.cpp)
if(flume_sources)
  add_executable(froude_flume_verification ${flume_sources})
  target_link_libraries(froude_flume_verification PRIVATE froude_lib GTest::gtest_main froude_warnings)
  target_compile_definitions(froude_flume_verification PRIVATE ${test_defs})
  gtest_discover_tests(froude_flume_verification PROPERTIES LABELS flume TIMEOUT 600 DISCOVERY_TIMEOUT 60)
endif()

# Long validation runs (label "validation", 4-20 minutes each): not in the test suite; scripts/validate.sh
# runs them and writes their numbers to docs/validation.md.
file(GLOB validation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
if(validation_sources)
  add_executable(froude_validation ${validation_sources})
  target_link_libraries(froude_validation PRIVATE froude_lib GTest::gtest_main froude_warnings)
  target_compile_definitions(froude_validation PRIVATE ${test_defs})
  gtest_discover_tests(froude_validation PROPERTIES LABELS validation TIMEOUT 3600 DISCOVERY_TIMEOUT 60)
endif()

add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:froude> ${CMAKE_SOURCE_DIR}/cases)
set_tests_properties(cli PROPERTIES LABELS cli TIMEOUT 300)
# docs/case-reference.md against the schema (`froude keys --markdown`), and `froude keys TABLE`.
add_test(NAME case_reference COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_keys.sh $<TARGET_FILE:froude> ${CMAKE_SOURCE_DIR})
set_tests_properties(case_reference PROPERTIES LABELS cli TIMEOUT 60)
# Checkpoint and restart: killed and resumed runs against the uninterrupted ones, bit for bit.
add_test(NAME cli_checkpoint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_checkpoint.sh $<TARGET_FILE:froude> ${CMAKE_SOURCE_DIR}/cases)
set_tests_properties(cli_checkpoint PROPERTIES LABELS cli TIMEOUT 300)
# The layers (ARCHITECTURE.md): every include of src/froude/ points to its own layer or one below
# (engine never flume/ or study/, flume never study/), each layer folder has its LAYER.md, no source
# file over 500 lines.
add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_layers.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS cli TIMEOUT 60)
# scripts/validation_block.py (the "Latest long runs" block of docs/validation.md) on a synthetic log.
add_test(NAME validation_block COMMAND ${FROUDE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_validation_block.py)
set_tests_properties(validation_block PROPERTIES LABELS cli TIMEOUT 60)

# The study layer: the plotting script and report on a synthetic study (python3 with matplotlib), and
# `froude study` end to end on a tiny study (label "study").
add_test(NAME study_plots COMMAND ${FROUDE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/study/test_plots.py)
add_test(NAME study_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/test_study_cli.sh $<TARGET_FILE:froude>)
add_test(NAME study_shipped COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/test_shipped.sh $<TARGET_FILE:froude> ${CMAKE_SOURCE_DIR})
set_tests_properties(study_plots study_cli PROPERTIES LABELS study TIMEOUT 300)
set_tests_properties(study_shipped PROPERTIES LABELS study TIMEOUT 600)

# Fuzzing (label "fuzz", both builds): every shipped case mutated through `froude check`, a small flume
# run's folder mutated through `froude analyse` (tests/fuzz/fuzz_inputs.py, a fixed seed); exit 0 or 2
# with a key path or file named, never a crash, hang or sanitizer report. Bounded by --budget (s).
add_test(NAME fuzz_inputs COMMAND ${FROUDE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_inputs.py
         $<TARGET_FILE:froude> ${CMAKE_SOURCE_DIR}/cases --check 200 --analyse 40 --budget 80)
set_tests_properties(fuzz_inputs PROPERTIES LABELS fuzz TIMEOUT 300)
