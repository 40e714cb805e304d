cmake_minimum_required(VERSION 3.25)
project(sandwall VERSION 0.4.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SANDWALL_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
option(SANDWALL_TESTS "Build the test suite" ON)
option(SANDWALL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SANDWALL_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(SANDWALL_PYTHON "Build the sandwall Python module (pybind11, numpy)" ON)
option(SANDWALL_MPI "Build the domain decomposition over MPI (mpirun -np R sandwall bench), where MPI is found" ON)

find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)

# The Python module links the core into a shared object: the core is compiled as
# position-independent code then, without semantic interposition, so that calls
# inside it stay as direct (and inlinable) as in the executable.
if(SANDWALL_SANITIZE OR SANDWALL_FUZZ)
  set(SANDWALL_MPI OFF)     # the MPI runtime's own allocations are not ours to sanitize
  set(SANDWALL_PYTHON OFF)  # a sanitized extension would need the sanitizer preloaded into Python
endif()
# MPI is optional: without it (or with -DSANDWALL_MPI=OFF) the build is the
# one-process engine, bit for bit, and `sandwall` runs as before.
set(SANDWALL_HAVE_MPI 0)
if(SANDWALL_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(SANDWALL_HAVE_MPI 1)
  else()
    message(STATUS "MPI not found: building without the domain decomposition")
  endif()
endif()

if(SANDWALL_PYTHON)
  # Debian's interpreter, which Debian's numpy, pybind11 and pytest belong to, unless
  # another is named with -DPython_EXECUTABLE=...
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# No floating-point contraction: an FMA in one code path and not in another (vector
# body against scalar remainder of a loop split differently per thread count) would
# break bit-identical results across thread counts.
set(SANDWALL_FLAGS -Wall -Wextra -Wpedantic -ffp-contract=off)
if(SANDWALL_NATIVE AND NOT SANDWALL_SANITIZE)
  list(APPEND SANDWALL_FLAGS -march=native)
endif()
if(SANDWALL_SANITIZE)
  list(APPEND SANDWALL_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SANDWALL_FUZZ)
  list(APPEND SANDWALL_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The version and commit of the build (src/sandwall/core/version.hpp), regenerated at
# every build.
set(SANDWALL_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_custom_target(sandwall_version_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${SANDWALL_VERSION_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${SANDWALL_VERSION_CPP}
  COMMENT "Version of this build")

file(GLOB_RECURSE SANDWALL_SOURCES CONFIGURE_DEPENDS src/sandwall/*.cpp)
list(FILTER SANDWALL_SOURCES EXCLUDE REGEX "src/sandwall/cli/.*")
add_library(sandwall_core STATIC ${SANDWALL_SOURCES} ${SANDWALL_VERSION_CPP})
add_dependencies(sandwall_core sandwall_version_file)
target_include_directories(sandwall_core PUBLIC src)
target_compile_options(sandwall_core PUBLIC ${SANDWALL_FLAGS})
if(SANDWALL_PYTHON)
  target_compile_options(sandwall_core PUBLIC -fno-semantic-interposition)
endif()
target_compile_definitions(sandwall_core PRIVATE SANDWALL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(sandwall_core PUBLIC OpenMP::OpenMP_CXX fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_compile_definitions(sandwall_core PUBLIC SANDWALL_HAVE_MPI=${SANDWALL_HAVE_MPI})
if(SANDWALL_HAVE_MPI)
  target_link_libraries(sandwall_core PUBLIC MPI::MPI_CXX)
endif()

add_executable(sandwall src/sandwall/cli/main.cpp)
target_link_libraries(sandwall PRIVATE sandwall_core CLI11::CLI11)
target_compile_definitions(sandwall PRIVATE SANDWALL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
install(TARGETS sandwall RUNTIME DESTINATION bin)

if(SANDWALL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SANDWALL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SANDWALL_PYTHON)
  add_subdirectory(python)
endif()
