find_package(CLI11 REQUIRED)

file(GLOB SASIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sasim/*.cpp)
add_executable(sasim ${SASIM_CLI_SOURCES})
target_link_libraries(sasim PRIVATE sasim::sim sasim::sim_io sasim::predictor sasim::sas sasim::study CLI11::CLI11)
# `sasim validate` runs the SUMO cross-checks of validation/.
target_link_libraries(sasim PRIVATE sasim::validation)
target_compile_definitions(sasim PRIVATE SASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(SASIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
