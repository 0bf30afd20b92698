# What the Python module needs: an interpreter that imports numpy, its headers (python3-dev), numpy's
# headers and pybind11 (Debian's python3-numpy and pybind11-dev). Sets SYLVA_PYTHON_AVAILABLE.
#
# A python3 first on PATH that has no numpy (a pyenv or virtualenv interpreter) is passed over for the
# system's /usr/bin/python3. Pass -DPython3_EXECUTABLE=... to choose another interpreter.
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(_sylva_python_on_path NAMES python3 NO_CACHE)
  foreach(_sylva_candidate IN ITEMS ${_sylva_python_on_path} /usr/bin/python3)
    if(EXISTS "${_sylva_candidate}")
      execute_process(COMMAND "${_sylva_candidate}" -c "import numpy" RESULT_VARIABLE _sylva_rc OUTPUT_QUIET ERROR_QUIET)
      if(_sylva_rc EQUAL 0)
        set(Python3_EXECUTABLE "${_sylva_candidate}" CACHE FILEPATH "Python interpreter the sylva module is built for")
        break()
      endif()
    endif()
  endforeach()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(SYLVA_PYTHON_AVAILABLE ON)
  message(STATUS "sylva: Python module for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION})")
else()
  set(SYLVA_PYTHON_AVAILABLE OFF)
  message(STATUS "sylva: the Python module is off (it needs pybind11-dev, python3-dev and python3-numpy)")
endif()
