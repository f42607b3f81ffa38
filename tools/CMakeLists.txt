find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP_TOOLS REQUIRED IMPORTED_TARGET tomlplusplus)

# Twin runs, studies and their reports: shared by the CLI and the SUMO validation host.
add_library(sasim_study STATIC study/twin.cpp study/advisory_driver.cpp study/study.cpp study/report.cpp study/shard.cpp)
add_library(sasim::study ALIAS sasim_study)
target_include_directories(sasim_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/study)
target_link_libraries(sasim_study PUBLIC sasim::sim sasim::sim_io sasim::predictor sasim::sas
                      PRIVATE Eigen3::Eigen Threads::Threads PkgConfig::TOMLPP_TOOLS)

file(GLOB SASIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sasim/*.cpp)
add_executable(sasim ${SASIM_CLI_SOURCES})
target_link_libraries(sasim PRIVATE sasim::sim sasim::sim_io sasim::predictor sasim::sas sasim::study CLI11::CLI11)
# `sasim validate` runs the SUMO cross-checks of validation/.
target_link_libraries(sasim PRIVATE sasim::validation)
target_compile_definitions(sasim PRIVATE SASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(SASIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
