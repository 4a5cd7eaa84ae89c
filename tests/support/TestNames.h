#pragma once
// A data-driven test row's readable name as GoogleTest accepts it in a parameterized test's name
// (letters, digits and '_' only): every other character becomes '_'. For the name generator of
// INSTANTIATE_TEST_SUITE_P: [](const auto& info) { return nacre::test::testNameOf(info.param.name); }.
#include <cctype>
#include <string>

namespace nacre::test {

inline std::string testNameOf(std::string name) {
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

} // namespace nacre::test
