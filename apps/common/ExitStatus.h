#pragma once
// The exit statuses of Nacre's programs, and the one mapping from an engine exception to them.

namespace nacre::app {

enum ExitStatus { EXIT_OK = 0, EXIT_INTERNAL = 1, EXIT_BAD_INPUT = 2, EXIT_NO_CONTEXT = 3 };

// Call from inside a catch block: prints "<tool>: <message>" for the exception being handled and
// returns its status: bad input (invalid scene, missing index, unreadable environment map) 2, no GL
// context 3, anything else 1.
int exitStatusForCurrentException(const char* tool);

} // namespace nacre::app
