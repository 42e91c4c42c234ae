add_subdirectory(core)
if(IDEM_BUILD_LIGGGHTS)
  add_subdirectory(styles)
endif()
