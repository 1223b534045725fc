// A sandbox session on the null device with small airlight tables and the probe module, for
// tests that set parameters and look at the frames they produce.
#pragma once

#include <catch2/catch.hpp>
#include <memory>
#include <string>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "cli_options.hpp"
#include "module_setup.hpp"
#include "probe_module.hpp"
#include "sandbox_session.hpp"

namespace brume::test {

struct SandboxFixture {
  jobs::JobSystem jobs{{.worker_threads = 1}};
  std::unique_ptr<rhi::NullDevice> device = rhi::create_null_device({.jobs = &jobs});
  std::unique_ptr<sandbox::SandboxSession> session;
  ProbeModule* probe = nullptr;

  // The session's creation result (the error, when --set values are rejected).
  Status open(const std::string& scene, const std::vector<sandbox::ParameterAssignment>& sets = {}) {
    sandbox::CliOptions o;
    o.scene = scene;
    o.backend = sandbox::BackendKind::null;
    o.width = 160;
    o.height = 90;
    o.sets = sets;
    // The sandbox's own list, in its order, with small airlight tables: these tests are about
    // parameters reaching the frame, not table accuracy.
    std::vector<std::unique_ptr<render::RenderModule>> modules = sandbox::make_sandbox_modules({.small_airlight_tables = true});
    auto p = std::make_unique<ProbeModule>();
    probe = p.get();
    modules.push_back(std::move(p));
    auto s = sandbox::SandboxSession::create(o, *device, jobs, std::move(modules));
    if (!s) return s.error();
    session = std::move(s).value();
    return {};
  }

  void render(std::uint64_t index) {
    const double t = session->path().path().start_time_s() + 0.1 * static_cast<double>(index);
    const Status s = session->render_frame(index, t);
    INFO((s ? std::string() : s.error().message));
    REQUIRE(s.ok());
  }

  // Names of the passes the last frame executed.
  [[nodiscard]] std::vector<std::string> executed_passes() const {
    std::vector<std::string> names;
    const graph::FrameGraph& g = session->renderer().graph();
    for (std::uint32_t i : g.execution_order()) names.emplace_back(g.pass(i).name);
    return names;
  }
};

}  // namespace brume::test
