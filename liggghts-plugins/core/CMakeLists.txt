# Framework-free core: shapes, narrow phase, contact laws, drag laws.
# No LIGGGHTS or OpenFOAM header may be included here.
#
# CGAL (exact convex hulls) is confined to src/shape/convex_hull.cpp, compiled in its own
# object library: CGAL::CGAL adds -frounding-math, which must not reach the contact code.
find_package(CGAL REQUIRED)
add_library(idem_core_hull OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/src/shape/convex_hull.cpp)
target_include_directories(idem_core_hull PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(idem_core_hull PRIVATE Eigen3::Eigen CGAL::CGAL)

file(GLOB_RECURSE IDEM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM IDEM_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/shape/convex_hull.cpp)
add_library(idem_core STATIC ${IDEM_CORE_SOURCES} $<TARGET_OBJECTS:idem_core_hull>)
target_include_directories(idem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The hull object needs GMP/MPFR at link time; linking them (not CGAL::CGAL) keeps CGAL's
# compile options off the other sources.
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
target_link_libraries(idem_core PUBLIC Eigen3::Eigen PRIVATE ${GMP_LIBRARY} ${MPFR_LIBRARY})
# No errno from sqrt: the checks and their libm fall-back calls sat on every contact's path.
target_compile_options(idem_core PRIVATE -Wall -Wextra -fno-math-errno)
