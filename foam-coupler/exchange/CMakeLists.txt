# The DEM <-> CFD exchange: a named POSIX shared-memory segment, its layout, handshake and
# synchronisation. Framework-free: no LIGGGHTS, OpenFOAM or MPI header may be included here.
find_package(Threads REQUIRED)
file(GLOB IDEM_EXCHANGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(idem_exchange STATIC ${IDEM_EXCHANGE_SOURCES})
target_include_directories(idem_exchange PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(idem_exchange PUBLIC Threads::Threads rt)
target_compile_options(idem_exchange PRIVATE -Wall -Wextra)

# idem_exchange_bench (validation/perf-exchange): one exchange through the segment beside a
# memcpy of the same bytes and an MPI all-reduce exchange; run with mpirun -np 2. Not a test.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_executable(idem_exchange_bench bench/exchange_bench.cpp)
  target_link_libraries(idem_exchange_bench PRIVATE idem_exchange MPI::MPI_CXX)
  target_compile_definitions(idem_exchange_bench PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_compile_options(idem_exchange_bench PRIVATE -Wall -Wextra)
endif()
