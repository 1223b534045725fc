// SandboxApp: loads a scene, makes the device (GL window, GL headless or null), and runs frames.
#pragma once

#include "brume/base/error.hpp"
#include "cli_options.hpp"

namespace brume::sandbox {

// Runs the sandbox as the options say; returns the process exit code's cause as a Status.
[[nodiscard]] Status run_sandbox(const CliOptions& options);

}  // namespace brume::sandbox
