# Unit tests (label `unit`): framework-free, one gtest executable per layer.
# Integration tests (label `integration`): run liggghts-idem / idemFoam on small scripts.
find_package(GTest REQUIRED)
include(GoogleTest)

# Core (liggghts-plugins/core): tests/unit/core/**/*.cpp
file(GLOB_RECURSE IDEM_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/core/*.cpp)
add_executable(idem_core_tests ${IDEM_CORE_TESTS})
target_link_libraries(idem_core_tests PRIVATE idem_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(idem_core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
# All core tests once more in ONE process: CTest runs each test above in a fresh process, which
# hides results that depend on what ran before (a shape once depended on the heap's history).
add_test(NAME unit.core_tests_in_one_process COMMAND idem_core_tests)
set_tests_properties(unit.core_tests_in_one_process PROPERTIES LABELS unit)

# Exchange (foam-coupler/exchange): tests/unit/exchange/*.cpp
if(TARGET idem_exchange)
  file(GLOB IDEM_EXCHANGE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/exchange/*.cpp)
  if(IDEM_EXCHANGE_TESTS)
    add_executable(idem_exchange_tests ${IDEM_EXCHANGE_TESTS})
    target_link_libraries(idem_exchange_tests PRIVATE idem_exchange GTest::gtest GTest::gtest_main)
    gtest_discover_tests(idem_exchange_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endif()

add_subdirectory(integration)
