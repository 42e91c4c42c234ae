# The DEM <-> CFD exchange: the transports (a named POSIX shared-memory segment; MPI messages
# within one MPMD job), their layout, handshake and synchronisation. Framework-free: no LIGGGHTS
# or OpenFOAM header may be included here.
find_package(Threads REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)

# The split MPI world of an MPMD coupled run (mpi_world.h). Shared: its interposed MPI calls
# must come before libmpi in the programs that link it, and its state is one per process.
add_library(idem_mpi_world SHARED mpi_world/mpi_world.cpp)
target_include_directories(idem_mpi_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(idem_mpi_world PUBLIC MPI::MPI_CXX)
target_compile_definitions(idem_mpi_world PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
target_compile_options(idem_mpi_world PRIVATE -Wall -Wextra)
install(TARGETS idem_mpi_world LIBRARY DESTINATION lib)

file(GLOB IDEM_EXCHANGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(idem_exchange STATIC ${IDEM_EXCHANGE_SOURCES})
target_include_directories(idem_exchange PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(idem_exchange PUBLIC idem_mpi_world Threads::Threads rt)
target_compile_options(idem_exchange PRIVATE -Wall -Wextra)

# idem_exchange_bench (validation/perf-exchange): one exchange through the segment beside a
# memcpy of the same bytes and an MPI all-reduce exchange; run with mpirun -np 2. Not a test.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_executable(idem_exchange_bench bench/exchange_bench.cpp)
  target_link_libraries(idem_exchange_bench PRIVATE idem_exchange MPI::MPI_CXX)
  target_compile_definitions(idem_exchange_bench PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_compile_options(idem_exchange_bench PRIVATE -Wall -Wextra)
  # idem_exchange_bench_mpmd: shm, mpi and an all-reduce on A DEM + B CFD ranks of one MPMD job
  add_executable(idem_exchange_bench_mpmd bench/exchange_bench_mpmd.cpp)
  target_link_libraries(idem_exchange_bench_mpmd PRIVATE idem_mpi_world idem_exchange)
  target_compile_options(idem_exchange_bench_mpmd PRIVATE -Wall -Wextra)
endif()
