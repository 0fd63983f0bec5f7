# The Python module gustload (docs/python.md): the extension gustload._gustload (src/module.cpp and
# one src/bind_<component>.cpp per library component, gustload linked statically) and the package
# python/gustload/, laid out in the build tree as <build>/python/gustload/ so that
# PYTHONPATH=<build>/python imports it without installing.
find_package(Python 3.8 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(GUSTLOAD_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/gustload)
# NO_EXTRAS: no LTO (the static library is not LTO-built; LTO only slowed the link).
file(GLOB GUSTLOAD_PYTHON_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(gustload_python MODULE NO_EXTRAS ${GUSTLOAD_PYTHON_BINDINGS})
set_target_properties(gustload_python PROPERTIES
  OUTPUT_NAME _gustload
  LIBRARY_OUTPUT_DIRECTORY ${GUSTLOAD_PYTHON_PACKAGE_DIR})
target_link_libraries(gustload_python PRIVATE gustload::gustload fmt::fmt gustload_warnings)
target_compile_definitions(gustload_python PRIVATE GUSTLOAD_VERSION="${PROJECT_VERSION}")
set_target_properties(gustload_python PROPERTIES UNITY_BUILD ${GUSTLOAD_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)

# The pure-Python part of the package (modules, the extension's type stubs, the py.typed marker),
# copied at configure time (re-copied when it changes).
file(GLOB GUSTLOAD_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gustload/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/gustload/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/gustload/py.typed)
foreach(source ${GUSTLOAD_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${GUSTLOAD_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

if(GUSTLOAD_INSTALL)
  include(GNUInstallDirs)
  # A site-packages directory under the prefix (the posix_prefix layout that venvs use too).
  set(GUSTLOAD_PYTHON_INSTALL_DIR
      "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
      CACHE STRING "Where the gustload Python package is installed, relative to the prefix")
  install(TARGETS gustload_python LIBRARY DESTINATION ${GUSTLOAD_PYTHON_INSTALL_DIR}/gustload
          COMPONENT python)
  install(FILES ${GUSTLOAD_PYTHON_SOURCES} DESTINATION ${GUSTLOAD_PYTHON_INSTALL_DIR}/gustload
          COMPONENT python)
endif()

if(GUSTLOAD_BUILD_TESTS)
  # unittest (standard library) with numpy, scipy and hypothesis (Debian's python3-hypothesis) as
  # test dependencies. tests/test_cli_*.py run the CLI as well: labels python and cli, only when
  # the CLI is built (GUSTLOAD_CLI names it).
  # Hypothesis keeps its caches (the text strategies' character tables) in the build tree.
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "GUSTLOAD_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "PYTHONDONTWRITEBYTECODE=1" "HYPOTHESIS_STORAGE_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/hypothesis")
  file(GLOB GUSTLOAD_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${GUSTLOAD_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    set(labels python)
    set(env ${python_env})
    if(test_name MATCHES "^test_cli_")
      if(NOT TARGET gustload_cli)
        continue()
      endif()
      set(labels "python;cli")
      list(APPEND env "GUSTLOAD_CLI=$<TARGET_FILE:gustload_cli>")
    endif()
    add_test(NAME python.${test_name}
             COMMAND ${Python_EXECUTABLE} -m unittest -v ${test_name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${test_name} PROPERTIES LABELS "${labels}" ENVIRONMENT "${env}")
  endforeach()
  add_test(NAME python.example_fig12
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/fig12.py)
  set_tests_properties(python.example_fig12 PROPERTIES LABELS python ENVIRONMENT "${python_env}"
                       PASS_REGULAR_EXPRESSION "model 3 +-0\\.3502 g at 0\\.04 s")
  # Every shell and Python example of README.md and docs/*.md, run from a scratch copy of the
  # repository root and checked against the output and numbers its page quotes (the marker
  # convention: tests/docs/run_doc_examples.py). `ctest -L docs` selects them.
  if(TARGET gustload_cli)
    add_test(NAME docs.examples
             COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/docs/run_doc_examples.py
                     --source-dir ${PROJECT_SOURCE_DIR} --gustload $<TARGET_FILE:gustload_cli>
                     --python-path ${PROJECT_BINARY_DIR}/python --jobs 2)
    set_tests_properties(docs.examples PROPERTIES LABELS "docs;cli;python" TIMEOUT 900)
  endif()
  add_test(NAME docs.harness COMMAND ${Python_EXECUTABLE} -m unittest -v test_run_doc_examples
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/docs)
  set_tests_properties(docs.harness PROPERTIES LABELS "docs;unit" ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  # The typed usage test runs as a script too (test_stubs.py type-checks it).
  add_test(NAME python.typed_usage COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/typed_usage.py)
  set_tests_properties(python.typed_usage PROPERTIES LABELS python ENVIRONMENT "${python_env}"
                       PASS_REGULAR_EXPRESSION "model 3 at the c.g. -0\\.3502 g at 0\\.04 s")
  if(GUSTLOAD_INSTALL)
    # The install rule: the python component into a scratch prefix, imported from there alone.
    set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install-test)
    add_test(NAME python.install
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                     -DPYTHON=${Python_EXECUTABLE}
                     -DSITE=${prefix}/${GUSTLOAD_PYTHON_INSTALL_DIR}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.cmake)
    set_tests_properties(python.install PROPERTIES LABELS python)
  endif()
endif()
