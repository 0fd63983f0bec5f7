cmake_minimum_required(VERSION 3.25)
project(gustload VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Aircraft normal-acceleration prediction due to vertical gusts (Buck & Newman 2006)")

# The core library alone (gustload::core: numerics, models, winds, engines, the analyses that read
# no file), configured and built without toml++, netCDF or npm (offline): no records, no output,
# and so no CLI, tests, Python module, benchmarks or fuzz targets (they use everything).
option(GUSTLOAD_CORE_ONLY "Build gustload::core alone (no toml++, netCDF or npm needed)" OFF)
# Tests, benchmarks and install rules only when gustload is the top-level project (fmt/Ceres style).
set(GUSTLOAD_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
set(GUSTLOAD_FULL_TOP_LEVEL OFF)
if(GUSTLOAD_TOP_LEVEL AND NOT GUSTLOAD_CORE_ONLY)
  set(GUSTLOAD_FULL_TOP_LEVEL ON)
endif()
option(GUSTLOAD_BUILD_TESTS "Build the GoogleTest suite" ${GUSTLOAD_FULL_TOP_LEVEL})
option(GUSTLOAD_BUILD_BENCH "Build the Google Benchmark programs" ${GUSTLOAD_FULL_TOP_LEVEL})
set(GUSTLOAD_APPS_DEFAULT ON)
if(GUSTLOAD_CORE_ONLY)
  set(GUSTLOAD_APPS_DEFAULT OFF)
endif()
option(GUSTLOAD_BUILD_APPS "Build the gustload command-line tool" ${GUSTLOAD_APPS_DEFAULT})
option(GUSTLOAD_INSTALL "Generate install rules" ${GUSTLOAD_TOP_LEVEL})
option(GUSTLOAD_SANITIZE "Build the library and the CLI with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GUSTLOAD_WERROR "Treat warnings as errors" OFF)
option(GUSTLOAD_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; implies GUSTLOAD_SANITIZE)" OFF)
# The tests, the CLI and the Python module compile a few sources per compiler run: the inline code
# of the header-only libraries they all use (GoogleTest, CLI11, nlohmann-json, pybind11, fmt) is
# then compiled once per batch rather than once per source, about half the build. OFF compiles
# every source on its own (to check that each includes what it uses).
option(GUSTLOAD_UNITY_BUILD "Unity builds of the tests, CLI and Python module" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(GUSTLOAD_CORE_ONLY)
  foreach(part TESTS BENCH APPS FUZZ PYTHON)
    if(GUSTLOAD_BUILD_${part})
      message(FATAL_ERROR "GUSTLOAD_BUILD_${part} needs the whole library: it cannot go with "
                          "GUSTLOAD_CORE_ONLY (a build directory configured before keeps the old "
                          "value: set it OFF, or use a new build directory)")
    endif()
  endforeach()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
if(NOT GUSTLOAD_CORE_ONLY)
  find_package(tomlplusplus REQUIRED)   # TOML aircraft files (io/aircraft_toml.hpp)
  find_package(netCDF REQUIRED CONFIG)  # NetCDF records (io/netcdf_record.hpp); Debian libnetcdf-dev
endif()

add_library(gustload_warnings INTERFACE)
target_compile_options(gustload_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${GUSTLOAD_WERROR}>:-Werror>)
# Fuzzing (fuzz/, docs/fuzzing.md): every source, the library's included, gets libFuzzer's coverage
# instrumentation and ASan + UBSan; the fuzz targets link libFuzzer's main (fuzz/CMakeLists.txt).
if(GUSTLOAD_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GUSTLOAD_BUILD_FUZZ needs clang's libFuzzer: configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
  endif()
  set(GUSTLOAD_SANITIZE ON)
  # clang 14 leaves C++14 sized deallocation off by default (CacheAlignedAllocator uses it).
  add_compile_options(-fsanitize=fuzzer-no-link -fsized-deallocation)
  # CSV readers with a 4 KiB buffer (csv.hpp): fuzz inputs cross its end.
  add_compile_definitions(GUSTLOAD_CSV_BUFFER_BYTES=4096)
endif()
# Sanitizers instrument the product (the library and the CLI: gustload_instrumented; under
# GUSTLOAD_BUILD_FUZZ every source, fuzz targets included), not the tests' own code: instrumenting
# a test batch at -O1 took 46 s of compiling against 14 s (16 Dec 2026). Every executable links the
# sanitizers' runtime, so the library's accesses to heap buffers the tests allocate are checked;
# a test's stack arrays and literals have no guard bytes, and inline code the tests and the library
# share (Eigen, libstdc++, fmt) may be linked from the tests' unchecked copy: what the sanitizer
# stage no longer sees (the fuzz targets, instrumented throughout, cover the parsers). Tests see
# GUSTLOAD_SANITIZED (tests/CMakeLists.txt) to shorten their longest runs.
set(GUSTLOAD_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
add_library(gustload_instrumented INTERFACE)
if(GUSTLOAD_SANITIZE)
  if(GUSTLOAD_BUILD_FUZZ)
    add_compile_options(${GUSTLOAD_SANITIZE_FLAGS})
  else()
    target_compile_options(gustload_instrumented INTERFACE ${GUSTLOAD_SANITIZE_FLAGS})
  endif()
  # Everywhere: the sanitizers' allocation and free stacks run through the tests' frames too.
  add_compile_options(-fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Eigen allocates by hand-aligned malloc under AddressSanitizer (__SANITIZE_ADDRESS__): every
  # source, instrumented or not, must agree, or a vector allocated in one is freed by the other.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=0)
endif()

# The library in three components, cut by what they link (docs/architecture.md, "Components"),
# each a library of its own, and gustload::gustload linking all three:
#   core     base, numerics, model, wind, engine and the analyses that read no file: Eigen and
#            Threads at the interface, fmt privately
#   records  the record readers and writers (io: CSV, NetCDF, .npy, TOML aircraft, atomic output
#            files) and the sources of wind and analysis that read files: + toml++, netCDF
#   output   the HTML report (uPlot from npm embedded), gnuplot figures, JSON: + the report assets
# Sources are globbed (parallel work needs no list edits): a new source lands in output when it is
# in src/output/, in records when it is in src/io/ or named in GUSTLOAD_RECORDS_OUTSIDE_IO, in the
# core otherwise. The link checks below fail the build when a core source calls records or output
# (or a records source output): name it in GUSTLOAD_RECORDS_OUTSIDE_IO then. One seam keeps the
# cut free of cycles: make_wind (core) reads file: winds through a pointer the records library
# sets (src/wind/wind_file_reader.hpp).
file(GLOB GUSTLOAD_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*.cpp)
if(GUSTLOAD_BUILD_FUZZ)
  # No parser reaches the engines' vector kernels, and under clang with the sanitizers they are
  # the slowest sources to compile (one instantiation per instruction set): the fuzz targets,
  # which link the static libraries, never need them.
  list(FILTER GUSTLOAD_SOURCES EXCLUDE REGEX
       "/src/(engine/batch|engine/batch_kernels|engine/streaming|numerics/simd|analysis/batch_files)\\.cpp$")
endif()
set(GUSTLOAD_RECORDS_OUTSIDE_IO wind/wind_file analysis/validation analysis/derive_wind analysis/batch_files
    analysis/hazard_map_file analysis/exceedance)
list(JOIN GUSTLOAD_RECORDS_OUTSIDE_IO "|" records_named)
set(records_regex "/src/(io/[^/]+|${records_named})\\.cpp$")
set(output_regex "/src/output/[^/]+\\.cpp$")
set(GUSTLOAD_CORE_SOURCES ${GUSTLOAD_SOURCES})
list(FILTER GUSTLOAD_CORE_SOURCES EXCLUDE REGEX "${records_regex}|${output_regex}")
set(GUSTLOAD_RECORDS_SOURCES ${GUSTLOAD_SOURCES})
list(FILTER GUSTLOAD_RECORDS_SOURCES INCLUDE REGEX "${records_regex}")
set(GUSTLOAD_OUTPUT_SOURCES ${GUSTLOAD_SOURCES})
list(FILTER GUSTLOAD_OUTPUT_SOURCES INCLUDE REGEX "${output_regex}")

# The version (project() above) as a header: include/gustload/version.hpp.in, generated into the
# build tree and installed beside the other headers.
configure_file(include/gustload/version.hpp.in ${PROJECT_BINARY_DIR}/include/gustload/version.hpp @ONLY)

# gustload::<name> = the library gustload_<name> (libgustload_<name>.a), exported as <name>.
include(GNUInstallDirs)
function(gustload_add_component name)
  add_library(gustload_${name} ${ARGN})
  add_library(gustload::${name} ALIAS gustload_${name})
  set_target_properties(gustload_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(gustload_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  # fmt compiled (Debian's libfmt), not header-only: header-only added 6-7 s of compiling to each
  # source that formats (errors.cpp 1.5 -> 9.0 s, aircraft.cpp 2.9 -> 8.6 s), 21 of the core's 25,
  # in each of CI's builds, for a gain only to someone linking the installed static core without
  # libfmt, which building gustload needed anyway (libfmt-dev is the headers and the library).
  target_link_libraries(gustload_${name} PRIVATE fmt::fmt $<BUILD_INTERFACE:gustload_warnings>
                        $<BUILD_INTERFACE:gustload_instrumented>)
  target_compile_features(gustload_${name} PUBLIC cxx_std_20)
endfunction()

gustload_add_component(core ${GUSTLOAD_CORE_SOURCES})
target_link_libraries(gustload_core PUBLIC Eigen3::Eigen Threads::Threads)
# The engines' vector kernels: with GCC on x86-64 one per instruction set, picked at run time, and
# the portable ones (plain loops over the lanes) for every other compiler and CPU. ON builds the
# portable ones only, as there (CI tests them so: .ci/run; src/numerics/simd_lanes.hpp).
option(GUSTLOAD_PORTABLE_KERNELS "Build only the portable vector kernels (no x86-64 dispatch)" OFF)
if(GUSTLOAD_PORTABLE_KERNELS)
  target_compile_definitions(gustload_core PRIVATE GUSTLOAD_PORTABLE_KERNELS)
endif()
set(GUSTLOAD_COMPONENTS core)

if(NOT GUSTLOAD_CORE_ONLY)
  gustload_add_component(records ${GUSTLOAD_RECORDS_SOURCES})
  # The TOML parser: Debian's shared toml++, or, when fuzzing, its header-only form compiled into
  # the library so that its branches are instrumented too (a file the user gives goes through it).
  if(GUSTLOAD_BUILD_FUZZ)
    add_library(gustload_toml INTERFACE)
    target_include_directories(gustload_toml SYSTEM INTERFACE
      $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
    # Its debug assertions off, as in the Debian library gustload links otherwise (built with
    # NDEBUG; not NDEBUG here, which would turn them into __builtin_assume under clang): the one of
    # parse_key() fails on "[." although the parser then reports the TOML error it should
    # (marzer/tomlplusplus PR #301).
    target_compile_definitions(gustload_toml INTERFACE TOML_HEADER_ONLY=1)
    target_compile_options(gustload_toml INTERFACE "-DTOML_ASSERT(expr)=static_cast<void>(0)")
    set(GUSTLOAD_TOML $<BUILD_INTERFACE:gustload_toml>)  # not installed: nothing to export
  else()
    set(GUSTLOAD_TOML tomlplusplus::tomlplusplus)
  endif()
  target_link_libraries(gustload_records PUBLIC gustload_core PRIVATE ${GUSTLOAD_TOML} netCDF::netcdf)
  # Keeps src/wind/wind_file.cpp, which registers the file: wind reader with make_wind, in every
  # program that links the records (a static library contributes only the objects a program
  # references; make_wind names none of them). ld64 prefixes C symbols with an underscore.
  target_link_options(gustload_records INTERFACE
    "LINKER:-u,$<$<PLATFORM_ID:Darwin>:_>gustload_records_wind_file_reader")

  gustload_add_component(output ${GUSTLOAD_OUTPUT_SOURCES})
  target_link_libraries(gustload_output PUBLIC gustload_records)
  # The report's embedded assets (uPlot from npm, the page's template, script and style; report/):
  # compiled into the output library itself, so the installed library needs nothing beside it.
  # Needs npm.
  add_subdirectory(report)
  target_sources(gustload_output PRIVATE $<TARGET_OBJECTS:gustload_report_assets>)
  target_include_directories(gustload_output PRIVATE ${PROJECT_SOURCE_DIR}/report)
  list(APPEND GUSTLOAD_COMPONENTS records output)

  # Everything: what the CLI, the tests, the Python module and most programs link.
  add_library(gustload INTERFACE)
  add_library(gustload::gustload ALIAS gustload)
  target_link_libraries(gustload INTERFACE gustload_output gustload_records gustload_core)
endif()

# Link checks: each component with every object in (whole archive) as a shared library that may
# leave no symbol undefined, given only the components below it and its own dependencies. A
# source that calls into a component above its own fails here, at build time, rather than in a
# user's program. GNU-style linkers only; not under the sanitizers (their runtime is the
# executable's, so a shared library leaves its symbols undefined).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT GUSTLOAD_SANITIZE AND NOT BUILD_SHARED_LIBS)
  file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/link_check.cpp
       CONTENT "// Empty: a link check takes its code from the archive it links whole (CMakeLists.txt).\n")
  foreach(component ${GUSTLOAD_COMPONENTS})
    add_library(gustload_${component}_link_check SHARED ${PROJECT_BINARY_DIR}/link_check.cpp)
    target_link_libraries(gustload_${component}_link_check PRIVATE
                          "$<LINK_LIBRARY:WHOLE_ARCHIVE,gustload_${component}>")
    target_link_options(gustload_${component}_link_check PRIVATE LINKER:--no-undefined)
  endforeach()
endif()

if(GUSTLOAD_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(GUSTLOAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Python module (python/, docs/python.md). On by default when top-level and pybind11 and a Python 3
# with its development files are found; never with the sanitizers (an ASan-built extension cannot
# load into a normal interpreter). /usr/bin/python3 is preferred: it has Debian's numpy.
set(GUSTLOAD_PYTHON_DEFAULT OFF)
if(GUSTLOAD_FULL_TOP_LEVEL AND NOT GUSTLOAD_SANITIZE)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the module")
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(GUSTLOAD_PYTHON_DEFAULT ON)
  endif()
endif()
option(GUSTLOAD_BUILD_PYTHON "Build the Python module (pybind11 + NumPy)" ${GUSTLOAD_PYTHON_DEFAULT})
if(GUSTLOAD_BUILD_PYTHON AND GUSTLOAD_SANITIZE)
  message(WARNING "GUSTLOAD_BUILD_PYTHON is ignored with GUSTLOAD_SANITIZE")
elseif(GUSTLOAD_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# One version everywhere (tests/version_test.cmake): the CLI's, the report's, the Python module's
# and the CMake package's are the project VERSION. Here, where the CLI and the module are known.
if(GUSTLOAD_BUILD_TESTS AND TARGET gustload_cli)
  set(version_test_args)
  set(version_test_labels "unit;cli")
  if(TARGET gustload_python)
    list(APPEND version_test_args -DPYTHON=${Python_EXECUTABLE} -DPYTHONPATH=${PROJECT_BINARY_DIR}/python)
    list(APPEND version_test_labels python)
  endif()
  if(GUSTLOAD_INSTALL)  # the package version file is written with the install rules
    list(APPEND version_test_args -DPACKAGE_VERSION_FILE=${PROJECT_BINARY_DIR}/gustloadConfigVersion.cmake)
  endif()
  add_test(NAME Version.CliReportPythonAndPackageGiveTheProjectVersion
           COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION} "-DCLI=$<TARGET_FILE:gustload_cli>"
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/tests/version-test
                   ${version_test_args} -P ${PROJECT_SOURCE_DIR}/tests/version_test.cmake)
  set_tests_properties(Version.CliReportPythonAndPackageGiveTheProjectVersion
                       PROPERTIES LABELS "${version_test_labels}")
endif()

if(GUSTLOAD_BUILD_FUZZ)
  enable_testing()  # ctest --preset fuzz: each target over its corpora (fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

if(GUSTLOAD_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks disabled")
  endif()
endif()

if(GUSTLOAD_INSTALL)
  include(CMakePackageConfigHelpers)
  list(TRANSFORM GUSTLOAD_COMPONENTS PREPEND gustload_ OUTPUT_VARIABLE GUSTLOAD_INSTALLED_TARGETS)
  if(TARGET gustload)
    list(APPEND GUSTLOAD_INSTALLED_TARGETS gustload)
  endif()
  install(TARGETS ${GUSTLOAD_INSTALLED_TARGETS} EXPORT gustloadTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # Every header, also in a core-only install (gustload.hpp includes them all; what they declare
  # of records and output then does not link).
  install(DIRECTORY include/gustload DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
  install(FILES ${PROJECT_BINARY_DIR}/include/gustload/version.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gustload)
  install(EXPORT gustloadTargets NAMESPACE gustload:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gustload)
  configure_package_config_file(cmake/gustloadConfig.cmake.in
    ${PROJECT_BINARY_DIR}/gustloadConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gustload)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/gustloadConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/gustloadConfig.cmake ${PROJECT_BINARY_DIR}/gustloadConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gustload)
endif()
