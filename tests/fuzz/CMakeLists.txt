# libFuzzer harnesses (clang only): the TOML scenario and study readers and the SUMO XML readers.
# Built with -DSASIM_BUILD_FUZZERS=ON (see tests/fuzz/README.md); tools/test --fuzz runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SASIM_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(pugixml REQUIRED)

set(SASIM_FUZZ_SUMO_NET ${CMAKE_CURRENT_SOURCE_DIR}/../data/import/two-phase.net.xml)
foreach(name scenario study sumo_net sumo_inputs)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE sasim::sim sasim::sim_io sasim::study)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    SASIM_FUZZ_NETWORK="${PROJECT_SOURCE_DIR}/networks/simple-intersection.toml"
    SASIM_FUZZ_SUMO_NET="${SASIM_FUZZ_SUMO_NET}")
endforeach()
