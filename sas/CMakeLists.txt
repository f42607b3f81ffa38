# sasim::sas — the Speed Advisory System: constant-rate trajectory shapes and the advisory
# that turns a predicted green window into a speed cap. Host-agnostic.
file(GLOB SAS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sasim_sas STATIC ${SAS_SOURCES})
add_library(sasim::sas ALIAS sasim_sas)
target_include_directories(sasim_sas
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sasim_sas PUBLIC sasim::predictor sasim::sim)
add_subdirectory(study)
