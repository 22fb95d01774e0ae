#pragma once
// The run against its reference: the closed forms' depth profiles and fronts (Ritter, Stoker),
// Martin & Moyce's surge front, and Buchner's wall loads beside the experiment and the converged
// 2D solution.
#include <memory>

#include "engine/observe/recorder.hpp"

namespace dambreak {

std::unique_ptr<Recorder> validation_recorder(const RecorderSetup& setup);

}  // namespace dambreak
