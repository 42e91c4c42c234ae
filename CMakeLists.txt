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

option(IDEM_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer build (tests/sanitize.sh)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The sanitizer build (label `sanitize`, run by tests/sanitize.sh in its own build directory):
# every iDEM target -- idem_core, idem_exchange, the styles, liggghts-idem, the unit tests --
# is compiled and linked with ASan + UBSan; a UB finding aborts the test instead of printing
# and going on. The third-party libraries liggghts-idem loads (Debian's libliggghts, Open MPI)
# stay uninstrumented: ASan still checks every access made by iDEM's code and catches frees of
# anything it allocated, and its allocator replaces malloc for the whole process.
# idemFoam is not part of it (configure with -DIDEM_BUILD_FOAM=OFF): see tests/sanitize.sh.
if(IDEM_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "IDEM_SANITIZE needs gcc or clang")
  endif()
  set(IDEM_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                          -fno-sanitize-recover=undefined)
  add_compile_options(${IDEM_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "iDEM: sanitizer build (${IDEM_SANITIZE_FLAGS})")
endif()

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
