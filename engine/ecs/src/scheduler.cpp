// Scheduler implementation: validation of declared sets, conflict edges, submission to the job system.
#include "brume/ecs/scheduler.hpp"

#include <algorithm>
#include <exception>

#include <fmt/format.h>

namespace brume::ecs {

namespace {

bool intersects(const std::vector<ComponentId>& a, const std::vector<ComponentId>& b) {
  for (ComponentId x : a)
    if (std::find(b.begin(), b.end(), x) != b.end()) return true;
  return false;
}

bool has_duplicate(std::vector<ComponentId> v, ComponentId& dup) {
  std::sort(v.begin(), v.end());
  auto it = std::adjacent_find(v.begin(), v.end());
  if (it == v.end()) return false;
  dup = *it;
  return true;
}

Error scheduler_error(SchedulerError code, std::string message) {
  return Error{static_cast<int>(code), std::move(message)};
}

}  // namespace

Status Scheduler::add_system(SystemDesc desc) {
  if (desc.name.empty())
    return scheduler_error(SchedulerError::kEmptyName, "Scheduler::add_system: SystemDesc.name is empty");
  for (const System& s : systems_) {
    if (s.desc.name == desc.name)
      return scheduler_error(SchedulerError::kDuplicateName,
                             fmt::format("Scheduler::add_system: system '{}' already exists", desc.name));
  }
  if (!desc.run)
    return scheduler_error(SchedulerError::kMissingFunction,
                           fmt::format("Scheduler::add_system: system '{}': SystemDesc.run is empty", desc.name));
  ComponentId dup = 0;
  if (has_duplicate(desc.reads, dup) || has_duplicate(desc.writes, dup))
    return scheduler_error(SchedulerError::kDuplicateType,
                           fmt::format("Scheduler::add_system: system '{}': component id {} is listed "
                                       "twice in reads or in writes",
                                       desc.name, dup));
  for (ComponentId r : desc.reads) {
    if (std::find(desc.writes.begin(), desc.writes.end(), r) != desc.writes.end())
      return scheduler_error(SchedulerError::kReadAndWrite,
                             fmt::format("Scheduler::add_system: system '{}': component id {} is in "
                                         "both reads and writes (declare it in writes only)",
                                         desc.name, r));
  }
  System sys{std::move(desc), {}};
  for (std::uint32_t j = 0; j < systems_.size(); ++j) {
    const SystemDesc& earlier = systems_[j].desc;
    const bool conflict = intersects(earlier.writes, sys.desc.reads) ||
                          intersects(earlier.writes, sys.desc.writes) ||
                          intersects(earlier.reads, sys.desc.writes);
    if (conflict) sys.deps.push_back(j);
  }
  systems_.push_back(std::move(sys));
  return {};
}

const std::string& Scheduler::name(std::uint32_t system) const {
  BRUME_ASSERT(system < systems_.size(), "Scheduler::name: no such system");
  return systems_[system].desc.name;
}

const std::vector<std::uint32_t>& Scheduler::dependencies(std::uint32_t system) const {
  BRUME_ASSERT(system < systems_.size(), "Scheduler::dependencies: no such system");
  return systems_[system].deps;
}

void Scheduler::run(Registry& registry, jobs::JobSystem& jobs) {
  for (System& s : systems_)
    if (s.desc.prepare) s.desc.prepare(registry);
  std::vector<jobs::JobHandle> handles(systems_.size());
  std::vector<jobs::JobHandle> deps;
  for (std::uint32_t i = 0; i < systems_.size(); ++i) {
    deps.clear();
    for (std::uint32_t d : systems_[i].deps) deps.push_back(handles[d]);
    auto* fn = &systems_[i].desc.run;
    handles[i] = jobs.submit([fn, &registry] { (*fn)(registry); }, deps);
  }
  std::exception_ptr first;
  for (jobs::JobHandle h : handles) {
    try {
      jobs.wait(h);
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

std::string Scheduler::to_dot() const {
  std::string out = "digraph systems {\n";
  for (std::uint32_t i = 0; i < systems_.size(); ++i) {
    out += fmt::format("  s{} [label=\"{}\"];\n", i, systems_[i].desc.name);
    for (std::uint32_t d : systems_[i].deps) out += fmt::format("  s{} -> s{};\n", d, i);
  }
  out += "}\n";
  return out;
}

}  // namespace brume::ecs
