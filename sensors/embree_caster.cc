#include "sensors/embree_caster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstring>

#include "core/error.h"

namespace grove::sensors {
namespace {

constexpr size_t kStream = 256;  // rays per rtcIntersect1M call

struct FilterData {
  const RayGeometry* geometry;
  size_t surface;
};

// Rejects hits on transparent texels of alpha-tested surfaces.
void AlphaFilter(const RTCFilterFunctionNArguments* args) {
  const auto* data = static_cast<const FilterData*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const float u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
    if (!data->geometry->Opaque(data->surface, prim, u, v)) args->valid[i] = 0;
  }
}

void Fill(const Ray& ray, RTCRayHit* rh) {
  rh->ray.org_x = static_cast<float>(ray.origin.x());
  rh->ray.org_y = static_cast<float>(ray.origin.y());
  rh->ray.org_z = static_cast<float>(ray.origin.z());
  rh->ray.dir_x = static_cast<float>(ray.direction.x());
  rh->ray.dir_y = static_cast<float>(ray.direction.y());
  rh->ray.dir_z = static_cast<float>(ray.direction.z());
  rh->ray.tnear = 0.0f;
  rh->ray.tfar =
      std::isinf(ray.max_range_m) ? std::numeric_limits<float>::infinity() : static_cast<float>(ray.max_range_m * (1.0 + 1e-6));
  rh->ray.time = 0.0f;
  rh->ray.mask = 0xffffffffu;
  rh->ray.id = 0;
  rh->ray.flags = 0;
  rh->hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh->hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace

struct EmbreeCaster::Impl {
  const RayGeometry* geometry = nullptr;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<FilterData> filters;  // one per surface, addressed by Embree's user pointer
  unsigned sphere_geom = RTC_INVALID_GEOMETRY_ID;

  void TraceStream(const Ray* rays, size_t n, RTCRayHit* buffer) const {
    for (size_t i = 0; i < n; ++i) Fill(rays[i], &buffer[i]);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect1M(scene, &context, buffer, static_cast<unsigned>(n), sizeof(RTCRayHit));
  }
};

EmbreeCaster::EmbreeCaster(const RayGeometry& geometry) : impl_(std::make_unique<Impl>()) {
  impl_->geometry = &geometry;
  impl_->device = rtcNewDevice("verbose=0");
  if (!impl_->device) throw core::RuntimeError("Embree: cannot create a device");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  impl_->filters.resize(geometry.surfaces.size());
  for (size_t s = 0; s < geometry.surfaces.size(); ++s) {
    const scenes::Mesh& mesh = *geometry.surfaces[s].mesh;
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.VertexCount()));
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.TriangleCount()));
    if (mesh.VertexCount() > 0) std::memcpy(vertices, mesh.positions.data(), mesh.VertexCount() * 12);
    if (mesh.TriangleCount() > 0) std::memcpy(indices, mesh.triangles.data(), mesh.TriangleCount() * 12);
    impl_->filters[s] = {&geometry, s};
    if (geometry.surfaces[s].alpha_texture) {
      rtcSetGeometryUserData(geom, &impl_->filters[s]);
      rtcSetGeometryIntersectFilterFunction(geom, AlphaFilter);
    }
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
    if (id != s) throw core::RuntimeError("Embree: unexpected geometry id");
  }
  if (!geometry.spheres.empty()) {
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), geometry.spheres.size()));
    for (size_t i = 0; i < geometry.spheres.size(); ++i) {
      const RaySphere& s = geometry.spheres[i];
      v[4 * i + 0] = static_cast<float>(s.center.x());
      v[4 * i + 1] = static_cast<float>(s.center.y());
      v[4 * i + 2] = static_cast<float>(s.center.z());
      v[4 * i + 3] = static_cast<float>(s.radius_m);
    }
    rtcCommitGeometry(geom);
    impl_->sphere_geom = rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) throw core::RuntimeError("Embree: scene build failed");
}

EmbreeCaster::~EmbreeCaster() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

void EmbreeCaster::Trace(std::span<const Ray> rays, std::span<RayHit> hits) const {
  alignas(64) RTCRayHit buffer[kStream];
  const RayGeometry& g = *impl_->geometry;
  for (size_t start = 0; start < rays.size(); start += kStream) {
    const size_t n = std::min(kStream, rays.size() - start);
    impl_->TraceStream(rays.data() + start, n, buffer);
    for (size_t i = 0; i < n; ++i) {
      const Ray& ray = rays[start + i];
      const RTCHit& h = buffer[i].hit;
      RayHit out;
      if (h.geomID == RTC_INVALID_GEOMETRY_ID) {
        // nothing within range
      } else if (h.geomID == impl_->sphere_geom) {
        const RaySphere& s = g.spheres[h.primID];
        out.range_m = RangeToSphere(ray, s);
        out.id = s.id;
        out.normal = (ray.origin + out.range_m * ray.direction - s.center) / s.radius_m;
      } else {
        const scenes::Mesh& mesh = *g.surfaces[h.geomID].mesh;
        const auto& t = mesh.triangles[h.primID];
        const Eigen::Vector3d a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(),
                              c = mesh.positions[t[2]].cast<double>();
        out.range_m = RangeToTriangle(ray, a, b, c);
        out.id = mesh.ids[t[0]];
        out.normal = (b - a).cross(c - a).normalized();
        if (out.normal.dot(ray.direction) > 0) out.normal = -out.normal;
      }
      if (out.id != 0 && !(out.range_m <= ray.max_range_m && out.range_m >= 0.0)) out = RayHit{};
      hits[start + i] = out;
    }
  }
}

size_t EmbreeCaster::TraceRaw(std::span<const Ray> rays) const {
  alignas(64) RTCRayHit buffer[kStream];
  size_t hit = 0;
  for (size_t start = 0; start < rays.size(); start += kStream) {
    const size_t n = std::min(kStream, rays.size() - start);
    impl_->TraceStream(rays.data() + start, n, buffer);
    for (size_t i = 0; i < n; ++i) hit += buffer[i].hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }
  return hit;
}

}  // namespace grove::sensors
