# LIGGGHTS adapters: thin style classes calling the core, and the liggghts-idem executable.
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATH_SUFFIXES liggghts REQUIRED)
find_library(LIGGGHTS_LIBRARY liggghts REQUIRED)

file(GLOB IDEM_STYLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM IDEM_STYLE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_idem.cpp)
if(NOT IDEM_BUILD_COUPLER)  # fix couple/foam needs the exchange library of foam-coupler/
  list(REMOVE_ITEM IDEM_STYLE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fix_couple_foam.cpp)
endif()
add_library(idem_styles STATIC ${IDEM_STYLE_SOURCES})
target_include_directories(idem_styles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${LIGGGHTS_INCLUDE_DIR})
# Debian's libliggghts was built without SUPERQUADRIC_ACTIVE_FLAG / NONSPHERICAL_ACTIVE_FLAG and
# with 32-bit tags: define none of those, or class layouts differ from the library's.
target_compile_definitions(idem_styles PRIVATE IDEM_VERSION="${PROJECT_VERSION}"
                           $<$<NOT:$<BOOL:${IDEM_BUILD_COUPLER}>>:IDEM_WITHOUT_COUPLER>)
target_link_libraries(idem_styles PUBLIC idem_core MPI::MPI_CXX ${LIGGGHTS_LIBRARY})
target_compile_options(idem_styles PRIVATE -Wall -fno-math-errno)

add_executable(liggghts-idem liggghts_idem.cpp)
target_link_libraries(liggghts-idem PRIVATE idem_styles ${CMAKE_DL_LIBS})
# Export LAMMPS::post_create so that the library's PLT calls bind to ours.
target_link_options(liggghts-idem PRIVATE "LINKER:--export-dynamic-symbol=_ZN9LAMMPS_NS6LAMMPS11post_createEv")
install(TARGETS liggghts-idem RUNTIME DESTINATION bin)
