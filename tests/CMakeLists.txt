# Unit tests (label `unit`): framework-free, one gtest executable per layer.
# Integration tests (label `integration`): run liggghts-idem / idemFoam on small scripts.
# Sanitizer build (IDEM_SANITIZE, tests/sanitize.sh): label `sanitize` on every unit test run in
# one process per executable (under ASan a process per test would double CI's time for nothing)
# and on the integration tests of IDEM_SANITIZE_TESTS (tests/integration/CMakeLists.txt).
find_package(GTest REQUIRED)
include(GoogleTest)
if(IDEM_SANITIZE)
  # Every finding fails the test. The only thing switched off is said in tests/sanitize.supp:
  # leak detection in the integration tests (Open MPI and LIGGGHTS leak at exit);
  # IDEM_SANITIZER_ENV_MPI is the environment of those (tests/integration/CMakeLists.txt).
  set(_asan "halt_on_error=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1")
  set(_rest "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitize.supp:print_suppressions=0"
            "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  set(IDEM_SANITIZER_ENV "ASAN_OPTIONS=${_asan}" ${_rest})
  set(IDEM_SANITIZER_ENV_MPI "ASAN_OPTIONS=${_asan}:detect_leaks=0" ${_rest})
endif()

# Core (liggghts-plugins/core): tests/unit/core/**/*.cpp
file(GLOB_RECURSE IDEM_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/core/*.cpp)
add_executable(idem_core_tests ${IDEM_CORE_TESTS})
target_link_libraries(idem_core_tests PRIVATE idem_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(idem_core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# All core tests once more in ONE process: CTest runs each test above in a fresh process, which
# hides results that depend on what ran before (a shape once depended on the heap's history).
add_test(NAME unit.core_tests_in_one_process COMMAND idem_core_tests)
set_tests_properties(unit.core_tests_in_one_process PROPERTIES LABELS unit)
if(IDEM_SANITIZE)
  set_tests_properties(unit.core_tests_in_one_process PROPERTIES LABELS "unit;sanitize"
                       ENVIRONMENT "${IDEM_SANITIZER_ENV}")
endif()

# Exchange (foam-coupler/exchange): tests/unit/exchange/*.cpp
if(TARGET idem_exchange)
  file(GLOB IDEM_EXCHANGE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/exchange/*.cpp)
  if(IDEM_EXCHANGE_TESTS)
    add_executable(idem_exchange_tests ${IDEM_EXCHANGE_TESTS})
    target_link_libraries(idem_exchange_tests PRIVATE idem_exchange GTest::gtest GTest::gtest_main)
    gtest_discover_tests(idem_exchange_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
    if(IDEM_SANITIZE)
      add_test(NAME unit.exchange_tests_in_one_process COMMAND idem_exchange_tests)
      set_tests_properties(unit.exchange_tests_in_one_process PROPERTIES LABELS "unit;sanitize"
                           ENVIRONMENT "${IDEM_SANITIZER_ENV}")
    endif()
  endif()
endif()

add_subdirectory(integration)
