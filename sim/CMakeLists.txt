# sasim::sim — the corridor simulator: value types, physics, signal controllers, the stepping world.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/world/*.cpp)
add_library(sasim_sim STATIC ${SIM_SOURCES})
add_library(sasim::sim ALIAS sasim_sim)
target_include_directories(sasim_sim
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(sasim_sim PUBLIC cxx_std_20)

# sasim::sim_io — scenario files (TOML) and result files (CSV, XML). Kept apart so the
# simulator's public headers carry no parser or file-format dependency.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
file(GLOB SIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
add_library(sasim_sim_io STATIC ${SIM_IO_SOURCES})
add_library(sasim::sim_io ALIAS sasim_sim_io)
target_include_directories(sasim_sim_io
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(pugixml REQUIRED)
target_link_libraries(sasim_sim_io PUBLIC sasim::sim PRIVATE PkgConfig::TOMLPP pugixml::pugixml)
