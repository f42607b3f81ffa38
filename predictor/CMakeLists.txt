# sasim::predictor — Algorithm A (detector-based PASS/WAIT and green length), Algorithm B
# (empirical-CDF baseline) and the oracle. Host-agnostic: sees detector events and signal state only.
file(GLOB PREDICTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sasim_predictor STATIC ${PREDICTOR_SOURCES})
add_library(sasim::predictor ALIAS sasim_predictor)
target_include_directories(sasim_predictor
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sasim_predictor PUBLIC sasim::sim)
