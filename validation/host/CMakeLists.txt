# The SUMO host: sasim's controllers, predictors and speed advisory driving SUMO through libsumo,
# and the comparison of a study run on both hosts. Built only where libsumo is installed.
find_library(SASIM_LIBSUMOCPP sumocpp)
find_path(SASIM_LIBSUMO_INCLUDE libsumo/libsumo.h)
if(NOT SASIM_LIBSUMOCPP OR NOT SASIM_LIBSUMO_INCLUDE)
  message(STATUS "libsumo not found: sasim_sumo_host is not built")
  return()
endif()
find_package(pugixml REQUIRED)
get_filename_component(SASIM_HOST_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(CLI11 REQUIRED)

add_library(sasim_sumo_host_lib STATIC sumo_host.cpp host_study.cpp host_compare.cpp)
add_library(sasim::sumo_host ALIAS sasim_sumo_host_lib)
target_include_directories(sasim_sumo_host_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${SASIM_LIBSUMO_INCLUDE})
target_link_libraries(sasim_sumo_host_lib PUBLIC sasim::sim sasim::sim_io sasim::predictor sasim::sas sasim::study
                      ${SASIM_LIBSUMOCPP} PRIVATE pugixml::pugixml)

add_executable(sasim_sumo_host main.cpp)
target_link_libraries(sasim_sumo_host PRIVATE sasim::sumo_host CLI11::CLI11)
target_compile_definitions(sasim_sumo_host PRIVATE SASIM_SOURCE_DIR="${SASIM_HOST_SOURCE_ROOT}")

if(SASIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(sasim_sumo_host_tests sumo_host_test.cpp)
  target_link_libraries(sasim_sumo_host_tests PRIVATE sasim::sumo_host GTest::gtest GTest::gtest_main)
  target_compile_definitions(sasim_sumo_host_tests PRIVATE SASIM_SOURCE_DIR="${SASIM_HOST_SOURCE_ROOT}")
  # netconvert and SUMO read SUMO_HOME for their XML schemas and data files.
  gtest_discover_tests(sasim_sumo_host_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 120)
endif()
