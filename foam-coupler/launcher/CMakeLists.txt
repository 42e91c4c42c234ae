# idem-segment: name/inspect/remove exchange segments (the launcher's cleanup). idem-run: the
# launcher of a coupled run (docs/idem-run.md). Both installed to <prefix>/bin.
add_executable(idem-segment idem_segment.cpp)
target_link_libraries(idem-segment PRIVATE idem_exchange)
install(TARGETS idem-segment RUNTIME DESTINATION bin)
set_target_properties(idem-segment PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")  # libidem_mpi_world
install(PROGRAMS idem-run DESTINATION bin)
# sourced by idem-run from its own folder
install(FILES checkpoints.sh DESTINATION bin)
