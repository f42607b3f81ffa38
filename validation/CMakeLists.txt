# SUMO cross-checks: the exporter's output run by SUMO 1.15 against sasim (exact mode on
# corridors, distributions on the simple network), as a library for `sasim validate` and tests.
find_package(pugixml REQUIRED)
file(GLOB VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sasim_validation STATIC ${VALIDATION_SOURCES})
add_library(sasim::validation ALIAS sasim_validation)
target_include_directories(sasim_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sasim_validation PUBLIC sasim::sim sasim::sim_io PRIVATE pugixml::pugixml)
find_package(Threads REQUIRED)
target_link_libraries(sasim_validation PRIVATE Threads::Threads)

if(SASIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Exact-mode cases and the reduced distribution check; they skip when sumo or netconvert is
  # not on PATH.
  file(GLOB VALIDATION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(sasim_validation_tests ${VALIDATION_TEST_SOURCES})
  target_link_libraries(sasim_validation_tests PRIVATE sasim::validation GTest::gtest GTest::gtest_main)
  target_compile_definitions(sasim_validation_tests PRIVATE SASIM_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(sasim_validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 300)
endif()

# The SUMO host: the same controllers, predictor and SAS driving SUMO through libsumo.
if(SASIM_BUILD_VALIDATION)
  find_library(LIBSUMOCPP sumocpp)
  find_path(LIBSUMO_INCLUDE libsumo/libsumo.h)
  if(NOT LIBSUMOCPP OR NOT LIBSUMO_INCLUDE)
    message(STATUS "libsumo not found: the SUMO validation host is not built")
  else()
    message(STATUS "libsumo found: ${LIBSUMOCPP}")
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/host/CMakeLists.txt)
    add_subdirectory(host)
  endif()
endif()
