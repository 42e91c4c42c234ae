# Integration tests (label `integration`): each folder tests/integration/<name>/ with a run.sh
# becomes the CTest test integration.<name>. The scripts find the executables in $LIGGGHTS_IDEM
# and $IDEMFOAM and must exit non-zero when a check fails, printing what was compared with what
# (exit 77 = skipped). Folders named idemfoam_* need idemFoam (label `foam` too); coupled_* and
# suffusion_* need both programs (labels `foam` and `coupled`); the others need liggghts-idem.
# Folders without run.sh (idemfoam_lib) hold shared helpers. The folders of IDEM_LONG_TESTS take
# longer than CI's budget allows: label `long` too (tests/run.sh leaves them out unless
# IDEM_LONG_TESTS=1), timeout 1800 s.
set(IDEM_LONG_TESTS suffusion_quasi_spheres)
# The integration tests that the sanitizer build runs too (label `sanitize`, tests/sanitize.sh):
# short polyhedral scenes on 1 and 2 MPI ranks that go through the contact history's growth,
# compaction, atom copies (sorting) and migration.
set(IDEM_SANITIZE_TESTS polyhedron_collision history_stress)
set(_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;IDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};WM_PROJECT_DIR=/usr/share/openfoam")
if(IDEM_SANITIZE)
  # no leak detection here: tests/sanitize.supp says why
  list(APPEND _env ${IDEM_SANITIZER_ENV_MPI})
endif()
if(TARGET liggghts-idem)
  list(APPEND _env "LIGGGHTS_IDEM=$<TARGET_FILE:liggghts-idem>")
endif()
if(TARGET idemFoam)
  list(APPEND _env "IDEMFOAM=$<TARGET_FILE:idemFoam>")
endif()
# idemfoam_cell_locator's checker: the coupling's cellLocator against OpenFOAM's own search
if(TARGET idemCouplingModels)
  add_executable(cellLocatorCheck ${CMAKE_CURRENT_SOURCE_DIR}/idemfoam_cell_locator/cellLocatorCheck.C)
  idem_foam_target(cellLocatorCheck)
  target_link_libraries(cellLocatorCheck PRIVATE idemCouplingModels)
  list(APPEND _env "CELL_LOCATOR_CHECK=$<TARGET_FILE:cellLocatorCheck>")
  # idemfoam_voidfraction_divided's: the divided model's shares for listed balls
  add_executable(dividedSharesCheck ${CMAKE_CURRENT_SOURCE_DIR}/idemfoam_voidfraction_divided/dividedSharesCheck.C)
  idem_foam_target(dividedSharesCheck)
  target_link_libraries(dividedSharesCheck PRIVATE idemCouplingModels)
  list(APPEND _env "DIVIDED_SHARES_CHECK=$<TARGET_FILE:dividedSharesCheck>")
endif()

file(GLOB IDEM_INTEGRATION_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${IDEM_INTEGRATION_DIRS})
  if(NOT IS_DIRECTORY ${dir} OR NOT EXISTS ${dir}/run.sh)
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  if(name MATCHES "^idemfoam_")
    if(NOT TARGET idemFoam)
      continue()
    endif()
    set(_labels "integration;foam")
  elseif(name MATCHES "^(coupled_|suffusion_)")  # coupled runs: both programs
    if(NOT TARGET idemFoam OR NOT TARGET liggghts-idem)
      continue()
    endif()
    set(_labels "integration;foam;coupled")
  else()
    if(NOT TARGET liggghts-idem)
      continue()
    endif()
    set(_labels "integration")
  endif()
  set(_timeout 600)
  if(IDEM_SANITIZE AND name IN_LIST IDEM_SANITIZE_TESTS)
    list(APPEND _labels sanitize)
  endif()
  if(name IN_LIST IDEM_LONG_TESTS)
    list(APPEND _labels long)
    set(_timeout 1800)
  endif()
  add_test(NAME integration.${name} COMMAND bash ${dir}/run.sh
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(integration.${name} PROPERTIES LABELS "${_labels}" SKIP_RETURN_CODE 77
                       TIMEOUT ${_timeout} ENVIRONMENT "${_env}")
endforeach()

# The suffusion analysis modules on synthetic data with known answers (python only, ~1 s):
# anisotropy (eqs. 22-24), strong/weak split, section areas against volumes, pore measures.
add_test(NAME integration.suffusion_analysis
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/suffusion_mini/analysis_test.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(integration.suffusion_analysis PROPERTIES LABELS integration TIMEOUT 120)

# The quick contact validation (Chung & Ooi tests 1-3 and one oblique impact, within tolerance).
if(TARGET liggghts-idem AND EXISTS ${PROJECT_SOURCE_DIR}/validation/contact/run.sh)
  add_test(NAME integration.contact_validation_quick
           COMMAND bash ${PROJECT_SOURCE_DIR}/validation/contact/run.sh --quick
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(integration.contact_validation_quick PROPERTIES LABELS integration
    TIMEOUT 600 ENVIRONMENT "LIGGGHTS_EXE=$<TARGET_FILE:liggghts-idem>")
endif()
