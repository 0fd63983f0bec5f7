# ctest python.install: installs the python component into a scratch prefix and imports gustload
# from there (PYTHONPATH = that site-packages only), so the install rule is exercised.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --component python
                RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed (${code})")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${SITE} PYTHONDONTWRITEBYTECODE=1 ${PYTHON} -c
          "import gustload, sys; f = gustload.__file__; assert f.startswith(sys.argv[1]), f; print('installed gustload', gustload.__version__, 'at', f, '-', len(gustload.conditions()), 'conditions')"
          ${SITE}
  WORKING_DIRECTORY ${PREFIX}  # not the build tree: python -c puts the working directory on sys.path
  RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "importing the installed gustload failed (${code})")
endif()
