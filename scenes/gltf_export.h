// The grove as glTF 2.0 binary (truth/grove.glb): meshes, normals, texture coordinates, PNG
// textures in buffer views; node extras carry class, tree and id base, and each primitive's
// `_INSTANCE` attribute the instance number, so id = id_base + _INSTANCE. The meshes keep the
// world's Z-up coordinates; the scene's one root node (`world_z_up`) rotates them −90° about x,
// so a glTF viewer (Y-up) sees the grove upright.
#pragma once

#include <string>

#include "scenes/grove.h"

namespace grove::scenes {

// The .glb file's bytes.
std::string ExportGlb(const Grove& grove);

}  // namespace grove::scenes
