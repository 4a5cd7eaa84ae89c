#include "common/ExitStatus.h"

#include "environment/EnvironmentMap.h"
#include "gl/Context.h"
#include "image/Image.h"
#include "scene/Gltf.h"

#include <iostream>
#include <stdexcept>

namespace nacre::app {

int exitStatusForCurrentException(const char* tool) {
    try {
        throw;
    } catch (const scene::LoadError& error) {
        std::cerr << tool << ": " << error.what() << "\n";
        return EXIT_BAD_INPUT;
    } catch (const std::out_of_range& error) { // a --scene or --camera the file lacks
        std::cerr << tool << ": " << error.what() << "\n";
        return EXIT_BAD_INPUT;
    } catch (const environment::EnvironmentError& error) { // an unreadable map is bad input
        std::cerr << tool << ": " << error.what() << "\n";
        return EXIT_BAD_INPUT;
    } catch (const gl::ContextError& error) {
        std::cerr << tool << ": " << error.what() << "\n";
        return EXIT_NO_CONTEXT;
    } catch (const image::ImageError& error) {
        std::cerr << tool << ": " << error.what() << "\n";
        return EXIT_INTERNAL;
    } catch (const std::exception& error) {
        std::cerr << tool << ": error: " << error.what() << "\n";
        return EXIT_INTERNAL;
    }
}

} // namespace nacre::app
