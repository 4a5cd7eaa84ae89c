# Stiff cases (assets/stiff/ and spheres built in code): finite, bright enough, saturating, and equal
# to the CPU twins of the shading formulas. See docs/numerics.md.
nacre_add_gtest(NAME stiff_tests GL SOURCES StiffFrames.cpp StiffScenesGLTest.cpp MaterialExtremesGLTest.cpp
    DEPS nacre::render nacre::shading nacre::image nacre_app_common nacre_test_support)
