#pragma once
// KHR_materials_variants: a file's named alternatives of its materials (a shoe in three colorways). The
// loader keeps each primitive's (variant, material) pairs and its default material; selecting a variant
// switches every mapped primitive to that variant's material, and the others back to their default.
// Select before the scene's GpuScene is made: only the materials drawn are uploaded.

#include "scene/Scene.h"

#include <optional>
#include <string>

namespace nacre::scene {

// The variant a user names: its name, or its index. Throws LoadError naming the file and listing the
// variants when the scene has none of that name or index.
int findMaterialVariant(const Scene& scene, const std::string& nameOrIndex);

// Every primitive's material for `variant` (nullopt: the file's defaults).
void selectMaterialVariant(Scene& scene, std::optional<int> variant);

} // namespace nacre::scene
