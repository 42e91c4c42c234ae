# The DEM <-> CFD exchange: a named POSIX shared-memory segment, its layout, handshake and
# synchronisation. Framework-free: no LIGGGHTS, OpenFOAM or MPI header may be included here.
find_package(Threads REQUIRED)
file(GLOB IDEM_EXCHANGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(idem_exchange STATIC ${IDEM_EXCHANGE_SOURCES})
target_include_directories(idem_exchange PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(idem_exchange PUBLIC Threads::Threads rt)
target_compile_options(idem_exchange PRIVATE -Wall -Wextra)
