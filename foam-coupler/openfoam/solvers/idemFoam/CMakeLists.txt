# idemFoam: transient PISO solver of the locally averaged incompressible Navier-Stokes
# equations (eqs. 1-2 of the seed paper) with the iDEM coupling hook. docs/idemFoam.md.
add_executable(idemFoam idemFoam.C)
idem_foam_target(idemFoam)
target_include_directories(idemFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# idem_mpi_world first: its MPI calls come before libmpi's (libPstream's MPI_COMM_WORLD is this
# program's ranks in an MPMD coupled job, transport mpi)
target_link_libraries(idemFoam PRIVATE idem_mpi_world idemCouplingModels)
install(TARGETS idemFoam idemCouplingModels RUNTIME DESTINATION bin LIBRARY DESTINATION lib)
set_target_properties(idemFoam PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
