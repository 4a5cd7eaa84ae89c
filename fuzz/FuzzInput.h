#pragma once
// The loaders under fuzzing read files (their real entry points), so each input is written to a file
// of its own in a per-process folder under $TMPDIR (/dev/shm when it exists: no disk writes), with the
// extension that picks the loader's path (.gltf, .glb, .hdr, .exr, .txt).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace nacre::fuzz {

inline std::filesystem::path inputFolder() {
    static const std::filesystem::path folder = [] {
        const std::filesystem::path shm = "/dev/shm";
        const std::filesystem::path root =
            std::filesystem::is_directory(shm) ? shm : std::filesystem::temp_directory_path();
        std::filesystem::path f = root / ("nacre-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(f);
        return f;
    }();
    return folder;
}

// Writes the input to <folder>/input<extension> and returns that path.
inline std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size,
                                        const std::string& extension) {
    const std::filesystem::path file = inputFolder() / ("input" + extension);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return file;
}

} // namespace nacre::fuzz
