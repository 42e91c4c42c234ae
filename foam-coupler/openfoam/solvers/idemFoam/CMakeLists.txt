# idemFoam: transient PISO solver of the locally averaged incompressible Navier-Stokes
# equations (eqs. 1-2 of the seed paper) with the iDEM coupling hook. docs/idemFoam.md.
add_executable(idemFoam idemFoam.C)
idem_foam_target(idemFoam)
target_include_directories(idemFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(idemFoam PRIVATE idemCouplingModels)
install(TARGETS idemFoam idemCouplingModels RUNTIME DESTINATION bin LIBRARY DESTINATION lib)
set_target_properties(idemFoam PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
