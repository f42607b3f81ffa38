# sasim::study — twin runs (SAS on and off on the same random streams), the Monte-Carlo grid of a
# study, its measures and report, and the advisory driver that routes a host's detector events to
# sas::CorridorAdvisory. Host-agnostic: the native simulator and the SUMO host both use it.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP_STUDY REQUIRED IMPORTED_TARGET tomlplusplus)

file(GLOB STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sasim_study STATIC ${STUDY_SOURCES})
add_library(sasim::study ALIAS sasim_study)
target_include_directories(sasim_study
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sasim_study PUBLIC sasim::sim sasim::sim_io sasim::predictor sasim::sas
                      PRIVATE Eigen3::Eigen Threads::Threads PkgConfig::TOMLPP_STUDY)
