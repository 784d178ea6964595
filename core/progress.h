// How a long computation says how far it is: what it is doing, `done` of `total` steps. The
// caller decides how to show it (app/progress.h); an empty function: silent.
#pragma once

#include <functional>

namespace grove::core {

using ProgressFn = std::function<void(const char* what, int done, int total)>;

}  // namespace grove::core
