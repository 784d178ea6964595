// The grove as glTF 2.0 binary (truth/grove.glb): meshes, normals, texture coordinates, PNG
// textures in buffer views; node extras carry class, tree and id base, and each primitive's
// `_INSTANCE` attribute the instance number, so id = id_base + _INSTANCE.
#pragma once

#include <cstdint>
#include <vector>

#include "scenes/grove.h"

namespace grove::scenes {

std::vector<std::uint8_t> ExportGlb(const Grove& grove);

}  // namespace grove::scenes
