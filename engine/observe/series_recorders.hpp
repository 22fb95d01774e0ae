#pragma once
// The recorders of the time series a case may ask for under `outputs`, one type each.
#include <memory>

#include "engine/observe/recorder.hpp"

namespace dambreak {

std::unique_ptr<Recorder> front_recorder(const RecorderSetup& setup);          // leading edge
std::unique_ptr<Recorder> gauge_recorder(const RecorderSetup& setup);          // depths at fixed x
std::unique_ptr<Recorder> probe_recorder(const RecorderSetup& setup);          // pressure at points
std::unique_ptr<Recorder> splash_recorder(const RecorderSetup& setup);         // highest water in an x window
std::unique_ptr<Recorder> runup_recorder(const RecorderSetup& setup);          // highest water near a wall
std::unique_ptr<Recorder> wall_pressure_recorder(const RecorderSetup& setup);  // sensors up a wall
std::unique_ptr<Recorder> face_pressure_recorder(const RecorderSetup& setup);  // sensors on any face
std::unique_ptr<Recorder> cavity_recorder(const RecorderSetup& setup);         // enclosed air
std::unique_ptr<Recorder> frame_recorder(const RecorderSetup& setup);          // particle snapshots
std::unique_ptr<Recorder> energy_recorder(const RecorderSetup& setup);         // the fluid's energy budget

}  // namespace dambreak
