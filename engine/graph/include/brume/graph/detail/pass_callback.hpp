// PassCallback: the type-erased execute lambda and pass data that FrameGraph::add_pass stores per pass.
#pragma once

#include <utility>

#include "brume/graph/execute_context.hpp"
#include "brume/graph/pass_resources.hpp"

namespace brume::graph {

namespace detail {

class PassCallback {
 public:
  virtual ~PassCallback() = default;
  virtual void execute(const PassResources& resources, ExecuteContext& context) const = 0;
};

template <class Data, class Execute>
class PassCallbackImpl final : public PassCallback {
 public:
  explicit PassCallbackImpl(Execute&& e) : execute_(std::move(e)) {}
  explicit PassCallbackImpl(const Execute& e) : execute_(e) {}
  void execute(const PassResources& resources, ExecuteContext& context) const override {
    execute_(data, resources, context);
  }
  Data data{};

 private:
  Execute execute_;
};
}  // namespace detail

}  // namespace brume::graph
