# foam-coupler/openfoam: idemFoam and its coupling models, built with plain CMake against
# Debian's OpenFOAM v1912 libraries (/usr/lib/lib*.so) and the headers that
# prepare-headers.sh extracts from the matching source package (see docs/idemFoam.md).
set(IDEM_OPENFOAM_SRC "/usr/local/share/idem/openfoam-src" CACHE PATH
    "OpenFOAM 1912.200626 source tree with lnInclude dirs (made by foam-coupler/openfoam/prepare-headers.sh)")

if(NOT EXISTS "${IDEM_OPENFOAM_SRC}/src/finiteVolume/lnInclude/fvCFD.H"
   OR NOT EXISTS "${IDEM_OPENFOAM_SRC}/.idem-openfoam-headers.stamp")
  message(WARNING
    "idemFoam is NOT built: no prepared OpenFOAM v1912 headers in IDEM_OPENFOAM_SRC=${IDEM_OPENFOAM_SRC}.\n"
    "Run (as root):  ${CMAKE_CURRENT_SOURCE_DIR}/prepare-headers.sh --prefix ${IDEM_OPENFOAM_SRC}\n"
    "then re-run cmake, or configure with -DIDEM_BUILD_FOAM=OFF to silence this.")
  return()
endif()
find_library(IDEM_FOAM_LIBOPENFOAM NAMES OpenFOAM PATHS /usr/lib NO_DEFAULT_PATH)
if(NOT IDEM_FOAM_LIBOPENFOAM)
  message(WARNING "idemFoam is NOT built: libOpenFOAM.so not found in /usr/lib (apt-get install openfoam).")
  return()
endif()
message(STATUS "idemFoam: OpenFOAM headers from ${IDEM_OPENFOAM_SRC}, libraries from /usr/lib")

# --- The OpenFOAM build contract (what Debian's wmake build used; PLATFORM.md) -----------------
set(_foam_src "${IDEM_OPENFOAM_SRC}/src")
add_library(idem_openfoam INTERFACE)
target_include_directories(idem_openfoam SYSTEM INTERFACE
  ${_foam_src}/finiteVolume/lnInclude
  ${_foam_src}/fvOptions/lnInclude
  ${_foam_src}/meshTools/lnInclude
  ${_foam_src}/sampling/lnInclude
  ${_foam_src}/surfMesh/lnInclude
  ${_foam_src}/fileFormats/lnInclude
  ${_foam_src}/TurbulenceModels/turbulenceModels/lnInclude
  ${_foam_src}/TurbulenceModels/incompressible/lnInclude
  ${_foam_src}/transportModels
  ${_foam_src}/transportModels/incompressible/lnInclude
  ${_foam_src}/transportModels/incompressible/singlePhaseTransportModel
  ${_foam_src}/OpenFOAM/lnInclude
  ${_foam_src}/OSspecific/POSIX/lnInclude)
target_compile_definitions(idem_openfoam INTERFACE
  OPENFOAM=1912 WM_DP WM_LABEL_SIZE=32 NoRepository)
target_compile_options(idem_openfoam INTERFACE
  -m64 -pthread -fPIC -O3 -ftemplate-depth-100
  -Wno-deprecated-copy -Wno-class-memaccess -Wno-unused-parameter)
# The Debian libraries have no SONAME: link by -l name. Without --add-needed the link
# fails on Foam::UPstream symbols (libPstream is only a dependency of libOpenFOAM).
target_link_options(idem_openfoam INTERFACE -m64 -pthread
  "LINKER:--add-needed" "LINKER:--no-as-needed")
target_link_libraries(idem_openfoam INTERFACE
  -lfiniteVolume -lfvOptions -lmeshTools -lsampling
  -lturbulenceModels -lincompressibleTurbulenceModels -lincompressibleTransportModels
  -lOpenFOAM -ldl -lm)

# OpenFOAM v1912's C++ is C++11/14 code; the project default (17) is set per target here.
function(idem_foam_target tgt)
  set_target_properties(${tgt} PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_link_libraries(${tgt} PRIVATE idem_openfoam)
endfunction()

# --- Coupling models (run-time selection; one folder per model) ------------------------------
file(GLOB_RECURSE IDEM_COUPLING_MODEL_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/couplingModels/*.C)
add_library(idemCouplingModels SHARED ${IDEM_COUPLING_MODEL_SOURCES})
idem_foam_target(idemCouplingModels)
# The models include the exchange library's and the core's C++17 headers (std::optional,
# Eigen); v1912's headers compile as C++17 too (PLATFORM.md). The physics of the drag laws,
# the fluid forces, the projected area and the shapes file is the core's (idem_core).
set_target_properties(idemCouplingModels PROPERTIES CXX_STANDARD 17)
target_link_libraries(idemCouplingModels PRIVATE idem_exchange idem_core)
# Every folder holding a model header (models and their sub-models, one folder each)
file(GLOB_RECURSE _idem_cm_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/couplingModels/*.H)
set(_idem_cm_dirs "")
foreach(h ${_idem_cm_headers})
  get_filename_component(d ${h} DIRECTORY)
  list(APPEND _idem_cm_dirs ${d})
endforeach()
list(REMOVE_DUPLICATES _idem_cm_dirs)
target_include_directories(idemCouplingModels PUBLIC ${_idem_cm_dirs})

# --- The solver ---------------------------------------------------------------------------
add_subdirectory(solvers/idemFoam)

# Integration tests: tests/integration/idemfoam_*/ (registered by tests/integration/CMakeLists.txt).
