# ctest BenchCompare.CopiedBuildFolderIsConfiguredFromItsOwnTree: bench/compare reuses its build
# folder only when CMake configured it from the tree bench/compare runs in. A folder copied with
# the tree (its CMakeCache.txt naming the original tree) would build inside the original; it is
# configured afresh from this tree instead. The cache below stands for such a copy: it names a
# tree that is not this one.
#
# cmake -DSOURCE_DIR=<repository> -DWORK_DIR=<empty dir> -P bench_compare_build_dir_test.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/build-bench)
file(WRITE ${WORK_DIR}/build-bench/CMakeCache.txt
     "CMAKE_HOME_DIRECTORY:INTERNAL=${WORK_DIR}/original-tree\n")
file(MAKE_DIRECTORY ${WORK_DIR}/original-tree)
execute_process(COMMAND ${CMAKE_COMMAND} -E env GUSTLOAD_BENCH_CONFIGURE_ONLY=1
                        ${SOURCE_DIR}/bench/compare --build-dir ${WORK_DIR}/build-bench
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "bench/compare failed (${code}):\n${err}")
endif()
if(NOT err MATCHES "configured from ${WORK_DIR}/original-tree")
  message(FATAL_ERROR "bench/compare did not say it reconfigures the copied folder:\n${err}")
endif()
file(STRINGS ${WORK_DIR}/build-bench/CMakeCache.txt home REGEX "^CMAKE_HOME_DIRECTORY:INTERNAL=")
file(REAL_PATH ${SOURCE_DIR} source_real)
if(NOT home STREQUAL "CMAKE_HOME_DIRECTORY:INTERNAL=${source_real}")
  message(FATAL_ERROR "the build folder names '${home}', not this tree ${source_real}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
