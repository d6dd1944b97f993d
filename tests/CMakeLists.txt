# Unit tests (fast, label "unit") and acceptance tests reading ../shared/reference (label "acceptance").
file(GLOB SORTIE_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(sortie_test_support STATIC ${SORTIE_TEST_SUPPORT})
target_include_directories(sortie_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sortie_test_support PUBLIC sortie_fdm GTest::gtest)
target_compile_definitions(sortie_test_support PRIVATE
  SORTIE_REFERENCE_DIR="${SORTIE_REFERENCE_DIR}"
  SORTIE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SORTIE_BINARY_DIR="${CMAKE_BINARY_DIR}")

# Each tests/unit/test_*.cpp and tests/acceptance/test_*.cpp is one test executable.
file(GLOB SORTIE_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${SORTIE_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  set(libs sortie_fdm)
  if(name MATCHES "^test_(trim|linearize)")
    list(APPEND libs sortie_trim sortie_linearize)
  endif()
  if(name MATCHES "^test_campaign")
    list(APPEND libs sortie_campaign)
  endif()
  sortie_add_test(unit_${name} SOURCES ${src} LIBS ${libs} LABELS unit)
endforeach()
file(GLOB SORTIE_ACCEPTANCE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/acceptance/test_*.cpp)
foreach(src ${SORTIE_ACCEPTANCE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  set(libs sortie_fdm)
  if(name MATCHES "^test_(trim|linearize)")
    list(APPEND libs sortie_trim sortie_linearize)
  endif()
  if(name MATCHES "^test_campaign")
    list(APPEND libs sortie_campaign)
  endif()
  if(name MATCHES "_h5$")
    list(APPEND libs sortie_hdf5)
  endif()
  sortie_add_test(acc_${name} SOURCES ${src} LIBS ${libs} LABELS acceptance)
  set_tests_properties(acc_${name} PROPERTIES ENVIRONMENT "SORTIE_EXE=$<TARGET_FILE:sortie>")
endforeach()

# CLI smoke runs.
add_test(NAME cli_version COMMAND sortie --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "sortie [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit [0-9a-f]+")
