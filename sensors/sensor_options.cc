#include "sensors/sensor_options.h"

namespace grove::sensors {

void SensorOptions::Visit(core::FieldVisitor& v) {
  v.Section("camera", [&](core::FieldVisitor& s) { camera.Visit(s); });
  v.Section("ladar", [&](core::FieldVisitor& s) { ladar.Visit(s); });
  v.Section("gps", [&](core::FieldVisitor& s) { gps.Visit(s); });
}

}  // namespace grove::sensors
