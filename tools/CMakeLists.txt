find_package(CLI11 REQUIRED)
file(GLOB SASIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sasim/*.cpp)
add_executable(sasim ${SASIM_CLI_SOURCES})
target_link_libraries(sasim PRIVATE sasim::sim sasim::sim_io sasim::predictor sasim::sas CLI11::CLI11)

if(SASIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
