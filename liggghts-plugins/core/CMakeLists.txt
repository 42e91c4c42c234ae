# Framework-free core: shapes, narrow phase, contact laws, drag laws.
# No LIGGGHTS or OpenFOAM header may be included here.
find_package(CGAL REQUIRED)  # header-only; convex hulls (src/shape/convex_hull.cpp only)
file(GLOB_RECURSE IDEM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(idem_core STATIC ${IDEM_CORE_SOURCES})
target_include_directories(idem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(idem_core PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)
target_compile_options(idem_core PRIVATE -Wall -Wextra)
