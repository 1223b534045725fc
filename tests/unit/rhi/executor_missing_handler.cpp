// Compiled by ctest, not linked: an executor that handles every command but Barrier must not
// compile through visit_command (rhi/executor_missing_handler expects the static_assert's
// message); with -DBRUME_WITH_BARRIER_HANDLER it is complete and must compile (rhi/executor_complete).
#include "brume/rhi/commands.hpp"

namespace {

using namespace brume::rhi;

struct Executor {
  void operator()(const cmd::BeginRenderPass&) {}
  void operator()(const cmd::EndRenderPass&) {}
  void operator()(const cmd::BindPipeline&) {}
  void operator()(const cmd::BindVertexBuffer&) {}
  void operator()(const cmd::BindIndexBuffer&) {}
  void operator()(const cmd::BindUniformBuffer&) {}
  void operator()(const cmd::BindStorageBuffer&) {}
  void operator()(const cmd::BindTexture&) {}
  void operator()(const cmd::BindImage&) {}
  void operator()(const cmd::PushUniforms&) {}
  void operator()(const cmd::SetViewport&) {}
  void operator()(const cmd::Draw&) {}
  void operator()(const cmd::DrawIndexed&) {}
  void operator()(const cmd::Dispatch&) {}
#ifdef BRUME_WITH_BARRIER_HANDLER
  void operator()(const cmd::Barrier&) {}
#endif
  void operator()(const cmd::UpdateBuffer&) {}
  void operator()(const cmd::CopyBuffer&) {}
  void operator()(const cmd::CopyTexture&) {}
  void operator()(const cmd::PushDebugGroup&) {}
  void operator()(const cmd::PopDebugGroup&) {}
  void operator()(const cmd::DebugLabel&) {}
  void operator()(const cmd::BeginTimer&) {}
  void operator()(const cmd::EndTimer&) {}
};

}  // namespace

void execute(const Command& c) {
  Executor e;
  visit_command(e, c);
}
