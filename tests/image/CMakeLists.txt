nacre_add_gtest(NAME image_tests
    SOURCES ImageIOTest.cpp ExrHeaderCheckTest.cpp AtomicWriteTest.cpp CompareTest.cpp FiniteStatsTest.cpp CropTest.cpp TestFolder.cpp
    DEPS nacre::image)

