# The SUMO host: the same controllers, predictor and SAS driving SUMO through libsumo.
find_library(LIBSUMOCPP sumocpp)
find_path(LIBSUMO_INCLUDE libsumo/libsumo.h)
if(NOT LIBSUMOCPP OR NOT LIBSUMO_INCLUDE)
  message(STATUS "libsumo not found: the SUMO validation host is not built")
  return()
endif()
message(STATUS "libsumo found: ${LIBSUMOCPP}")
