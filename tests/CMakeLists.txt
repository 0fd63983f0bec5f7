find_package(GTest REQUIRED)
include(GoogleTest)
# One source per component: tests/<layer>/<component>_test.cpp (the CLI's in tests/cli/). They build into two executables, so that
# a unity build (a few sources per compiler run) compiles GoogleTest's, fmt's and nlohmann-json's
# inline code once per batch instead of once per file -- the test build was the largest part of
# CI's two builds (Release and sanitizers):
#   unit_tests  every component's tests that call the library only    ctest label `unit`
#   cli_tests   the end-to-end ones that run the gustload binary        labels `unit` and `cli`
#               (run_cli() of cli_support.hpp, or GUSTLOAD_CLI directly)
# so a broken CLI source blocks cli_tests alone (`ctest -LE cli` runs the rest). A few sources
# stay executables of their own (kSeparateTests below). `build/tests/unit_tests --gtest_filter=X*`
# runs one group (GUSTLOAD_UNITY_BUILD: CMakeLists.txt).
# GUSTLOAD_CLI for every test: cli_support.hpp (also included for write_temp/error_of) names it.
# A path in a compile definition adds no build dependency; add_dependencies below does.
if(TARGET gustload_cli)
  set(cli_path "$<TARGET_FILE:gustload_cli>")
else()
  set(cli_path "gustload-not-built")
endif()
# Own executables: header_hygiene_test must compile without Eigen, which another source of its
# batch would bring in; streaming_test and streaming_hazard_test replace the global operator new
# (allocation_counter.hpp) to count the allocations of the code under test; batch_test and
# cli_batch_test (with streaming_test, the engine tests) build alone for CI's portable-kernel stage.
set(kSeparateTests header_hygiene_test streaming_test streaming_hazard_test batch_test cli_batch_test)

function(gustload_add_test_executable name labels)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gustload::gustload GTest::gtest_main Eigen3::Eigen fmt::fmt
                        gustload_warnings netCDF::netcdf)  # tests write NetCDF (netcdf_support.hpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    GUSTLOAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GUSTLOAD_CLI="${cli_path}"
    $<$<BOOL:${GUSTLOAD_SANITIZE}>:GUSTLOAD_SANITIZED>)
  # Batches of 6: with two cores, several batches compile at once (batches of 12 made CI's
  # sanitizer build slower: 728 s against 592 s for that stage, fresh clone, 16 Dec 2026).
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${GUSTLOAD_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 6)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS
    PROPERTIES LABELS unit)
  if("cli" IN_LIST labels)
    add_dependencies(${name} gustload_cli)
    # A second label cannot go through gtest_discover_tests' PROPERTIES (it flattens lists): set
    # both on the discovered tests in a script ctest includes after them.
    set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    # ${name}_TESTS is set by the discovered tests' file; before the first build ctest has only
    # the placeholder ${name}_NOT_BUILT, labelled too so that `-LE cli` leaves it out.
    file(WRITE ${label_script}
      "if(NOT DEFINED ${name}_TESTS)\n"
      "  set_tests_properties(${name}_NOT_BUILT PROPERTIES LABELS \"unit;cli\")\n"
      "elseif(${name}_TESTS)\n"
      "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"unit;cli\")\n"
      "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
  endif()
endfunction()

file(GLOB GUSTLOAD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
set(unit_sources)
set(cli_sources)
foreach(test_source ${GUSTLOAD_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  file(READ ${test_source} test_text)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${test_source})  # re-read on edit
  string(REGEX MATCH "run_cli\\(|GUSTLOAD_CLI" runs_cli "${test_text}")
  if(runs_cli AND NOT TARGET gustload_cli)
    message(STATUS "${test_name}: not built (it runs the CLI; GUSTLOAD_BUILD_APPS is OFF)")
  elseif(test_name IN_LIST kSeparateTests)
    if(runs_cli)
      gustload_add_test_executable(${test_name} "unit;cli" ${test_source})
    else()
      gustload_add_test_executable(${test_name} "unit" ${test_source})
    endif()
  elseif(runs_cli)
    list(APPEND cli_sources ${test_source})
  else()
    list(APPEND unit_sources ${test_source})
  endif()
endforeach()
gustload_add_test_executable(unit_tests "unit" ${unit_sources})
if(cli_sources)
  gustload_add_test_executable(cli_tests "unit;cli" ${cli_sources})
endif()

# The layers include only layers below them (scripts/check-layers.py, docs/architecture.md).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME Layers.NoIncludeRunsBackUp
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Layers.NoIncludeRunsBackUp PROPERTIES LABELS unit)
endif()

# bench/compare configures its build folder from the tree it runs in, never a copied cache's
# (tests/bench_compare_build_dir_test.cmake).
add_test(NAME BenchCompare.CopiedBuildFolderIsConfiguredFromItsOwnTree
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bench-compare-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_compare_build_dir_test.cmake)
set_tests_properties(BenchCompare.CopiedBuildFolderIsConfiguredFromItsOwnTree PROPERTIES LABELS unit)
