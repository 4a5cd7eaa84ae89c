nacre_add_gtest(NAME image_tests
    SOURCES ImageIOTest.cpp AtomicWriteTest.cpp CompareTest.cpp FiniteStatsTest.cpp CropTest.cpp TestFolder.cpp
    DEPS nacre::image)

# The image tools (nacre-imgcompare, nacre-imgstats) live in tests/tools, which tests/CMakeLists.txt
# does not list; they are brought in here, next to the library they wrap, until it does (the guard
# keeps this harmless once "tools" is listed before "image").
if(NOT TARGET nacre-imgcompare)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../tools ${CMAKE_CURRENT_BINARY_DIR}/../tools)
endif()
