cmake_minimum_required(VERSION 3.25)
project(sasim VERSION 0.1.0 DESCRIPTION "Speed-advisory corridor simulator" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SASIM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(SASIM_BUILD_TOOLS "Build the sasim command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(SASIM_BUILD_BENCH "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
option(SASIM_BUILD_VALIDATION "Build the SUMO validation host when libsumo is found" ${PROJECT_IS_TOP_LEVEL})
option(SASIM_WERROR "Treat warnings as errors" OFF)
option(SASIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SASIM_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (clang)" OFF)

# Floating-point results must not depend on whether the compiler fuses a*b+c:
# the bit-exact comparison with SUMO and the byte-identical outputs rely on it.
# sqrt and floor stay correctly rounded without errno; the flag only lets the compiler inline them.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno)
if(SASIM_WERROR)
  add_compile_options(-Werror)
endif()
if(SASIM_SANITIZE)
  # Any report is a failure: UBSan does not recover, so a test that triggers one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SASIM_BUILD_FUZZERS)
  # Coverage for libFuzzer in every library the harnesses call; the harnesses add the driver.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# The simulator's step is cut into one file per stage (sim/src/world/); link-time optimisation lets
# the compiler inline across them again (same results: no fused multiply-add, no fast math).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT SASIM_SANITIZE
   AND NOT SASIM_BUILD_FUZZERS)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT sasim_ipo LANGUAGES CXX)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ${sasim_ipo})
  # GCC 12 reports a std::string copy inlined across units at link time as a memcpy beyond
  # PTRDIFF_MAX (-Wstringop-overflow), a false positive that -Werror would turn into a failure.
  if(sasim_ipo)
    add_link_options(-Wno-stringop-overflow)
  endif()
endif()
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

add_subdirectory(sim)
add_subdirectory(predictor)
add_subdirectory(sas)

if(SASIM_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(SASIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SASIM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
# The SUMO cross-check library is part of `sasim validate`; validation/ builds the libsumo host
# only with SASIM_BUILD_VALIDATION.
add_subdirectory(validation)
