# nacre-bench-displacement: subdivision + displacement of a 100 000-triangle plane, per level and
# scheme: time, memory, and distance to the analytic height field (docs/displacement.md has the table).
if(NOT NACRE_BUILD_BENCH OR NOT TARGET benchmark::benchmark)
    return()
endif()
add_executable(nacre-bench-displacement DisplacementBench.cpp)
target_link_libraries(nacre-bench-displacement PRIVATE nacre::geometry benchmark::benchmark nacre_warnings)
