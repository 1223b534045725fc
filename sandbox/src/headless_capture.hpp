// Headless capture: fixed steps along the camera path; PNG frames, report.json, frame_times.png.
#pragma once

#include <string>

#include "brume/base/error.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "cli_options.hpp"
#include "sandbox_session.hpp"

namespace brume::sandbox {

// `null_device` is set when the backend is null: each frame's trace hash goes into the report.
Status run_capture(const CliOptions& options, SandboxSession& session, rhi::NullDevice* null_device,
                   const std::string& renderer_name);

}  // namespace brume::sandbox
