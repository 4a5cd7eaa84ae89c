# nacre-bench: Google Benchmark targets, outside ctest (docs/spatial.md gives the numbers and how to
# run them). Built when NACRE_BUILD_BENCH is on.
if(NOT NACRE_BUILD_BENCH OR NOT TARGET benchmark::benchmark)
    return()
endif()
add_executable(nacre-bench CullBench.cpp)
target_link_libraries(nacre-bench PRIVATE nacre::spatial benchmark::benchmark nacre_warnings)

# Subdivision + displacement error against run time (apps/bench/displacement, docs/displacement.md).
add_subdirectory(displacement)
