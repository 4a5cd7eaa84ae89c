# nacre-bench: renders scenes N frames and prints per-pass medians beside this machine's G-buffer
# floor (apps/bench/RenderBench.cpp, docs/lights.md), then every quality knob's error against time
# (KnobBench.cpp, docs/quality-knobs.md). Always built: it needs only the engine.
add_executable(nacre-bench RenderBench.cpp KnobBench.cpp MotionBench.cpp MaterialBench.cpp)
target_link_libraries(nacre-bench PRIVATE nacre::render nacre::shading nacre_app_common nacre_warnings)
target_compile_definitions(nacre-bench PRIVATE NACRE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    NACRE_SHARED_ASSETS="${NACRE_SHARED_ASSETS}")

# nacre-bench-culling: Google Benchmark targets, outside ctest (docs/spatial.md gives the numbers and
# how to run them). Built when NACRE_BUILD_BENCH is on.
if(NOT NACRE_BUILD_BENCH OR NOT TARGET benchmark::benchmark)
    return()
endif()
add_executable(nacre-bench-culling CullBench.cpp)
target_link_libraries(nacre-bench-culling PRIVATE nacre::spatial benchmark::benchmark nacre_warnings)

# Subdivision + displacement error against run time (apps/bench/displacement, docs/displacement.md).
add_subdirectory(displacement)
