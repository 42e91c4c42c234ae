add_subdirectory(exchange)
# The LIGGGHTS fix couple/foam (liggghts-plugins/styles/fix_couple_foam.*) speaks the exchange.
if(TARGET idem_styles)
  target_link_libraries(idem_styles PUBLIC idem_exchange)
endif()
# liggghts-idem gives LIGGGHTS its own ranks of an MPMD coupled job (transport mpi).
if(TARGET liggghts-idem)
  target_link_libraries(liggghts-idem PRIVATE idem_mpi_world)
  target_compile_definitions(liggghts-idem PRIVATE IDEM_MPI_WORLD)
  set_target_properties(liggghts-idem PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
endif()
# The launcher (idem-run) and its segment tool (idem-segment).
add_subdirectory(launcher)
option(IDEM_BUILD_FOAM "Build idemFoam (needs OpenFOAM headers from prepare-headers.sh)" ON)
if(IDEM_BUILD_FOAM)
  add_subdirectory(openfoam)
endif()
