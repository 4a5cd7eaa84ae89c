add_library(nacre_test_support STATIC GlContext.cpp Shapes.cpp)
target_include_directories(nacre_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(nacre_test_support PUBLIC nacre::gl nacre::scene GTest::gtest PRIVATE nacre_warnings)
# Header-only helpers for tests without a GL context (TestNames.h).
add_library(nacre_test_names INTERFACE)
target_include_directories(nacre_test_names INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
