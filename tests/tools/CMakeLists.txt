# Command-line image tools for tests and for people looking at test failures.
# Like every executable they land in <build>/bin.
add_executable(nacre-imgcompare ImgCompareMain.cpp ToolArguments.cpp)
target_link_libraries(nacre-imgcompare PRIVATE nacre::image nacre_warnings)

add_executable(nacre-imgstats ImgStatsMain.cpp ToolArguments.cpp)
target_link_libraries(nacre-imgstats PRIVATE nacre::image nacre_warnings)

add_executable(nacre-imgcrop ImgCropMain.cpp ToolArguments.cpp)
target_link_libraries(nacre-imgcrop PRIVATE nacre::image nacre_warnings)
