cmake_minimum_required(VERSION 3.20)
project(aeroform VERSION 0.2.0 LANGUAGES C CXX)

# options, declared once
option(AEROFORM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AEROFORM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(AEROFORM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AEROFORM_WERROR "Treat compiler warnings as errors" OFF)
option(AEROFORM_FUZZ "Build the libFuzzer targets (clang; with ASan and UBSan)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# dependencies: every one from a Debian package's own config file or pkg-config entry
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's root finders
find_package(PkgConfig REQUIRED)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(Deflate REQUIRED IMPORTED_TARGET libdeflate)  # the frames' image data (render/image)
include(GNUInstallDirs)

# GL back ends: each on by default where pkg-config finds it; at least one is needed
pkg_check_modules(EGL QUIET IMPORTED_TARGET egl)
pkg_check_modules(OSMesa QUIET IMPORTED_TARGET osmesa)
option(AEROFORM_EGL "Render through EGL (surfaceless or device platform)" ${EGL_FOUND})
option(AEROFORM_OSMESA "Render through OSMesa (Mesa before 25.1)" ${OSMesa_FOUND})
if(AEROFORM_EGL AND NOT EGL_FOUND)
  message(FATAL_ERROR "AEROFORM_EGL is ON but pkg-config finds no 'egl' (Debian: apt-get install libegl-dev)")
endif()
if(AEROFORM_OSMESA AND NOT OSMesa_FOUND)
  message(FATAL_ERROR "AEROFORM_OSMESA is ON but pkg-config finds no 'osmesa' (Debian: apt-get install libosmesa6-dev)")
endif()
if(NOT AEROFORM_EGL AND NOT AEROFORM_OSMESA)
  message(FATAL_ERROR "aeroform needs a GL back end, and neither EGL nor OSMesa is enabled or found. "
                      "Debian: apt-get install libegl-dev (EGL) or libosmesa6-dev (OSMesa, Mesa before 25.1)")
endif()
find_program(AEROFORM_GLAD glad)
if(NOT AEROFORM_GLAD)
  message(FATAL_ERROR "aeroform generates its GL loader with glad (Debian: apt-get install python3-glad)")
endif()
message(STATUS "aeroform GL back ends: EGL ${AEROFORM_EGL}, OSMesa ${AEROFORM_OSMESA}")

# the Python module: on by default where an interpreter with its headers and numpy, and pybind11,
# are found (Debian: python3-dev python3-numpy pybind11-dev; -DPython3_EXECUTABLE=/usr/bin/python3
# when python3 on the PATH is another interpreter)
find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 QUIET CONFIG)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(python_found ON)
else()
  set(python_found OFF)
  # why, in the words a user acts on
  if(NOT Python3_Interpreter_FOUND)
    set(python_missing "no Python 3 interpreter")
  elseif(NOT Python3_Development.Module_FOUND)
    set(python_missing "no headers for ${Python3_EXECUTABLE} (Debian: python3-dev)")
  elseif(NOT Python3_NumPy_FOUND)
    set(python_missing "no numpy for ${Python3_EXECUTABLE} (Debian: python3-numpy)")
  else()
    set(python_missing "no pybind11 (Debian: pybind11-dev)")
  endif()
endif()
option(AEROFORM_PYTHON "Build the Python module aeroform (pybind11)" ${python_found})
if(AEROFORM_PYTHON)
  if(NOT python_found)
    message(FATAL_ERROR "AEROFORM_PYTHON is ON but no Python 3 with its headers and numpy, or no pybind11, is found "
                        "(Debian: apt-get install python3-dev python3-numpy pybind11-dev; "
                        "-DPython3_EXECUTABLE=/usr/bin/python3)")
  endif()
  # the libraries go into a shared module too
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  message(STATUS "aeroform Python module: on, for ${Python3_EXECUTABLE} ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION}")
elseif(python_found)
  message(STATUS "aeroform Python module: off (AEROFORM_PYTHON=OFF); -DAEROFORM_PYTHON=ON builds it")
else()
  message(STATUS "aeroform Python module: off: ${python_missing}; install what is missing, or name an interpreter "
                 "that has it with -DPython3_EXECUTABLE=/usr/bin/python3")
endif()

# warnings and floating-point determinism for every aeroform target
add_library(aeroform_flags INTERFACE)
target_compile_options(aeroform_flags INTERFACE
  -Wall -Wextra -pedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wno-missing-field-initializers  # GCC warns on designated initialisers that rely on defaults
  -ffp-contract=off
  $<$<BOOL:${AEROFORM_WERROR}>:-Werror>)
if(AEROFORM_SANITIZE)
  target_compile_options(aeroform_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(aeroform_flags INTERFACE -fsanitize=address,undefined)
endif()

if(AEROFORM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AEROFORM_FUZZ needs clang: CC=clang CXX=clang++ cmake -DAEROFORM_FUZZ=ON ...")
  endif()
  target_compile_options(aeroform_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(aeroform_flags INTERFACE -fsanitize=address,undefined)
endif()

include(cmake/families.cmake)
add_subdirectory(engine)
add_subdirectory(render)
if(AEROFORM_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)
if(AEROFORM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(AEROFORM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
