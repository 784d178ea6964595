// The scenario's sensors: section — the camera, the LADAR and the GPS receiver.
#pragma once

#include "core/config.h"
#include "sensors/camera.h"
#include "sensors/gps.h"
#include "sensors/ladar.h"

namespace grove::sensors {

struct SensorOptions {
  CameraOptions camera;
  LadarOptions ladar;
  GpsOptions gps;
  void Visit(core::FieldVisitor& v);
};

}  // namespace grove::sensors
