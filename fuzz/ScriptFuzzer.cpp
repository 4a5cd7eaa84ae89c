// Fuzz target: the viewer's script parser (apps/view/Script.h), the text a user hands nacre-view with
// --script. A ScriptError is the parser refusing a line; anything else is a finding.
#include "FuzzInput.h"
#include "view/Script.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = nacre::fuzz::writeInput(data, size, ".txt");
    try {
        const auto events = nacre::view::readScript(file);
        for (const auto& event : events)
            for (std::size_t i = 0; i < event.arguments.size(); ++i) {
                try {
                    (void)event.number(i);
                } catch (const nacre::view::ScriptError&) {
                }
            }
    } catch (const nacre::view::ScriptError&) {
    }
    return 0;
}
