find_package(GTest REQUIRED)
find_package(pugixml REQUIRED)
include(GoogleTest)

# One test file per module under tests/unit; every *_test.cpp is part of the suite.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(sasim_unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(sasim_unit_tests PRIVATE sasim::sim sasim::sim_io sasim::predictor sasim::sas sasim::study
                      GTest::gtest GTest::gtest_main pugixml::pugixml)
target_include_directories(sasim_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sasim_unit_tests PRIVATE
  SASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SASIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SASIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
gtest_discover_tests(sasim_unit_tests DISCOVERY_TIMEOUT 60)

# Studies sharded through tools/cluster (GNU parallel with 2 local workers; a Slurm job array run
# by a stand-in sbatch) merge into the same files as the unsharded run.
if(TARGET sasim)
  add_test(NAME cluster.parallel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/parallel_test.sh $<TARGET_FILE:sasim>)
  add_test(NAME cluster.slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:sasim>)
  set_tests_properties(cluster.parallel PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  set_tests_properties(cluster.slurm PROPERTIES TIMEOUT 120)
endif()
