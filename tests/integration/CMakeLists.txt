# Integration tests (label `integration`): each folder tests/integration/<name>/ with a run.sh
# becomes the CTest test integration.<name>. The scripts find the executable in $LIGGGHTS_IDEM
# and must exit non-zero when a check fails, printing what was compared with what.
file(GLOB IDEM_INTEGRATION_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${IDEM_INTEGRATION_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/run.sh)
    get_filename_component(name ${dir} NAME)
    add_test(NAME integration.${name} COMMAND bash ${dir}/run.sh
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(integration.${name} PROPERTIES LABELS integration
      ENVIRONMENT "LIGGGHTS_IDEM=$<TARGET_FILE:liggghts-idem>;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;IDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endforeach()

# The quick contact validation (Chung & Ooi tests 1-3 and one oblique impact, within tolerance).
if(EXISTS ${PROJECT_SOURCE_DIR}/validation/contact/run.sh)
  add_test(NAME integration.contact_validation_quick
           COMMAND bash ${PROJECT_SOURCE_DIR}/validation/contact/run.sh --quick
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(integration.contact_validation_quick PROPERTIES LABELS integration
    ENVIRONMENT "LIGGGHTS_EXE=$<TARGET_FILE:liggghts-idem>")
endif()
