cmake_minimum_required(VERSION 3.18)
project(iDEM VERSION 0.1.0 LANGUAGES CXX)

# iDEM: polyhedral particles for LIGGGHTS 3.8 (Debian), coupled to OpenFOAM v1912.
# Layers (dependencies point down only; README "Layout"):
#   liggghts-plugins/styles -> liggghts-plugins/core (+ foam-coupler/exchange for fix couple/foam,
#   the LIGGGHTS side of the coupling, which lives with the other styles);
#   foam-coupler/openfoam -> foam-coupler/exchange, liggghts-plugins/core
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(IDEM_BUILD_LIGGGHTS "Build the LIGGGHTS styles and liggghts-idem" ON)
option(IDEM_BUILD_TESTS "Build the tests" ON)
option(IDEM_BUILD_COUPLER "Build foam-coupler (exchange, idemFoam) and fix couple/foam" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

enable_testing()

add_subdirectory(liggghts-plugins)
if(IDEM_BUILD_COUPLER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/foam-coupler/CMakeLists.txt)
  add_subdirectory(foam-coupler)
endif()
if(IDEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# Benchmark programs (not tests): narrowphase_vs_libs, built when libccd is found.
add_subdirectory(validation/perf-polyhedra)

install(DIRECTORY cases/ DESTINATION share/idem/cases USE_SOURCE_PERMISSIONS)
