find_package(benchmark REQUIRED)
add_executable(sasim_bench sim_bench.cpp)
target_link_libraries(sasim_bench PRIVATE sasim::sim sasim::sim_io benchmark::benchmark)
target_compile_definitions(sasim_bench PRIVATE SASIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
