// Messages that quote a file are printable (engine/scene/gltf/PrintableMessage.h): valid UTF-8 kept,
// every other byte written as \xNN, long text cut; and a file whose strings hold raw bytes gets a
// LoadError that is valid UTF-8 without control characters.
#include "scene/gltf/PrintableMessage.h"

#include "GltfWriter.h"
#include "support/TestNames.h"

#include <gtest/gtest.h>
#include <string>

namespace nacre::test {
namespace {

using scene::gltf::printableMessage;

struct Case {
    const char* name;
    std::string input, expected;
};

const Case CASES[] = {
    {"plain ASCII", "images[2]: not found", "images[2]: not found"},
    {"valid UTF-8", "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x8E\xA8", "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x8E\xA8"},
    {"a tab stays", "a\tb", "a\tb"},
    {"newline and escape", "a\nb\x1B[31m", "a\\x0Ab\\x1B[31m"},
    {"DEL", "a\x7F", "a\\x7F"},
    {"a lone continuation byte", "a\x80z", "a\\x80z"},
    {"a truncated sequence", "a\xE2\x82", "a\\xE2\\x82"},
    {"an overlong slash", "\xC0\xAF", "\\xC0\\xAF"},
    {"an overlong three-byte form", "\xE0\x80\xAF", "\\xE0\\x80\\xAF"},
    {"an encoded surrogate", "\xED\xA0\x80", "\\xED\\xA0\\x80"},
    {"above U+10FFFF", "\xF4\x90\x80\x80", "\\xF4\\x90\\x80\\x80"},
    {"a C1 control", "\xC2\x85", "\\xC2\\x85"},
    {"a NUL byte", std::string("a\0b", 3), "a\\x00b"},
};

class PrintableMessageTest : public testing::TestWithParam<Case> {};

TEST_P(PrintableMessageTest, EscapesWhatIsNotPrintableUtf8) {
    EXPECT_EQ(printableMessage(GetParam().input), GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(Cases, PrintableMessageTest, testing::ValuesIn(CASES),
                         [](const testing::TestParamInfo<Case>& param) {
                             return testNameOf(param.param.name);
                         });

TEST(PrintableMessage, CutsLongTextAtACharacterBoundary) {
    std::string text(10, 'a');
    text += "\xC3\xA9\xC3\xA9";
    EXPECT_EQ(printableMessage(text, 11), "aaaaaaaaaa\xC3\xA9... (2 more bytes)");
    EXPECT_EQ(printableMessage(std::string(5000, 'x')),
              std::string(scene::gltf::MAX_MESSAGE_BYTES, 'x') + "... (2952 more bytes)");
}

// A material name is not in messages, but an alphaMode string is quoted when unknown: raw bytes in it
// come out escaped.
TEST(PrintableMessage, LoadErrorsQuoteTheFileEscaped) {
    GltfWriter writer;
    writer.addMeshNode(trianglePrimitive(writer));
    writer.document["meshes"][0]["primitives"][0]["material"] = 0;
    std::string mode = "BL\x1B[2JEND";
    writer.document["materials"] = {{{"alphaMode", mode}}};
    const std::string message = loadErrorOf(writer.write(testFolder() / "escape.gltf"));
    EXPECT_NE(message.find("unknown alphaMode \"BL\\x1B[2JEND\""), std::string::npos) << message;
    for (char c : message) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 && c != '\t') << message;
}

} // namespace
} // namespace nacre::test
