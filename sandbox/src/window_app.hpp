// The windowed sandbox: GLFW window, Dear ImGui panels, camera path playback or free-fly.
#pragma once

#include "brume/base/error.hpp"
#include "brume/jobs/job_system.hpp"
#include "cli_options.hpp"

namespace brume::sandbox {

Status run_window(const CliOptions& options, jobs::JobSystem& jobs);

}  // namespace brume::sandbox
