// The grove as glTF 2.0 binary (truth/grove.glb): meshes, normals, texture coordinates, PNG
// textures in buffer views; node extras carry class, tree and id base, and each primitive's
// `_INSTANCE` attribute the instance number, so id = id_base + _INSTANCE. The meshes keep the
// world's Z-up coordinates; the scene's one root node (`world_z_up`) rotates them −90° about x,
// so a glTF viewer (Y-up) sees the grove upright.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "scenes/grove.h"

namespace grove::scenes {

using GlbSink = std::function<void(std::string_view)>;

// The .glb file's bytes, handed to `sink` in order; the buffer is never held whole (the grove's
// meshes are written from where they lie), so a 2 GB file costs no more than its JSON.
void StreamGlb(const Grove& grove, const GlbSink& sink);
// The same bytes in memory (small groves, tests).
std::string ExportGlb(const Grove& grove);
// The same bytes to `path`, atomically (core::AtomicFile).
void WriteGlb(const Grove& grove, const std::filesystem::path& path);

}  // namespace grove::scenes
