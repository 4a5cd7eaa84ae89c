nacre_add_gtest(NAME environment_tests SOURCES ShProjectionTest.cpp EnvironmentMapTest.cpp EnvironmentFuzzRegressionTest.cpp
    DEPS nacre::environment nacre::shading nacre::math)
