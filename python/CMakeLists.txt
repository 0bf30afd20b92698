# The Python module `sylva`, laid out in the build tree as an importable package:
#   <build>/python/sylva/__init__.py, _sylva.<abi>.so
# so that PYTHONPATH=<build>/python python3 -c 'import sylva' works (docs/python.md).
if(NOT SYLVA_PYTHON_AVAILABLE)
  message(FATAL_ERROR "SYLVA_BUILD_PYTHON is on, but pybind11, the Python headers or numpy were not found "
                      "(Debian: pybind11-dev python3-dev python3-numpy); install them or pass -DSYLVA_BUILD_PYTHON=OFF")
endif()

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/sylva)

pybind11_add_module(sylva_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/yaml_dict.cpp
  src/experiment.cpp
  src/scene.cpp
  src/goms.cpp
  src/lsystem.cpp
  src/plot.cpp
  src/report.cpp
)
target_link_libraries(sylva_python PRIVATE sylva::sylva Python3::NumPy sylva_warnings)
set_target_properties(sylva_python PROPERTIES OUTPUT_NAME _sylva LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python part of the package, copied beside the extension.
set(python_files
  sylva/__init__.py
  sylva/_results.py
  sylva/lut.py
  sylva/_sylva.pyi
  sylva/py.typed
)
set(copied)
foreach(f IN LISTS python_files)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_CURRENT_BINARY_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f} VERBATIM)
  list(APPEND copied ${CMAKE_CURRENT_BINARY_DIR}/${f})
endforeach()
# What the module was built for, so that an import by another interpreter says which to use.
configure_file(sylva/_build.py.in ${package_dir}/_build.py @ONLY)
add_custom_target(sylva_python_files ALL DEPENDS ${copied})
add_dependencies(sylva_python sylva_python_files)

# pip install of this folder, with no network: the package as built above.
configure_file(packaging/setup.py.in ${CMAKE_CURRENT_BINARY_DIR}/setup.py @ONLY)
configure_file(packaging/pyproject.toml ${CMAKE_CURRENT_BINARY_DIR}/pyproject.toml COPYONLY)

if(SYLVA_BUILD_TESTS)
  # pytest, with the module and the command-line tool of this build (the round trip compares the two).
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SYLVA_CLI=$<TARGET_FILE:sylva_cli>;SYLVA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 300)
  # pip install . from the repository root into a venv, building through this build (setup.py).
  add_test(NAME python.pip_install
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(python.pip_install PROPERTIES TIMEOUT 900 RESOURCE_LOCK sylva_python_build)
endif()
