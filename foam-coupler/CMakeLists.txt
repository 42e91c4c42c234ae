add_subdirectory(exchange)
# The LIGGGHTS fix couple/foam (liggghts-plugins/styles/fix_couple_foam.*) speaks the exchange.
if(TARGET idem_styles)
  target_link_libraries(idem_styles PUBLIC idem_exchange)
endif()
# The launcher (idem-run) and its segment tool (idem-segment).
add_subdirectory(launcher)
option(IDEM_BUILD_FOAM "Build idemFoam (needs OpenFOAM headers from prepare-headers.sh)" ON)
if(IDEM_BUILD_FOAM)
  add_subdirectory(openfoam)
endif()
