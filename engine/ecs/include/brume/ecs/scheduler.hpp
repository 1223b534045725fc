// Scheduler: systems declare the components they read and write; a job graph runs readers in parallel, writers alone.
//
// Graph rule (declaration order breaks ties): system i waits for every earlier system j that
// writes a type i reads or writes, or reads a type i writes. Two systems that only read a type
// never wait for each other. Systems run as jobs on a JobSystem; during run() they may read and
// write the values of their declared types (views, get, try_get) but must not create, destroy,
// emplace or remove: structural changes belong between runs.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/ecs/component_id.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"

namespace brume::ecs {

template <class... Ts>
struct Reads {};
template <class... Ts>
struct Writes {};

// Error codes of Scheduler::add_system (Error::code; the ecs row of error_ranges.hpp is 600-699).
#define BRUME_ECS_ERRORS(X)                                                                        \
  X(kEmptyName, 601, "SystemDesc.name is empty")                                                  \
  X(kDuplicateName, 602, "another system has this name")                                          \
  X(kMissingFunction, 603, "SystemDesc.run is empty")                                             \
  X(kReadAndWrite, 604, "a type is in both reads and writes (declare it in writes only)")         \
  X(kDuplicateType, 605, "a type is listed twice in reads or twice in writes")
BRUME_ERROR_CATALOGUE(SchedulerError, ecs, BRUME_ECS_ERRORS);

struct SystemDesc {
  std::string name;
  std::vector<ComponentId> reads;
  std::vector<ComponentId> writes;
  std::function<void(Registry&)> run;
  // Creates the storages of the declared types, so parallel systems never create one concurrently.
  std::function<void(Registry&)> prepare;
};

class Scheduler {
 public:
  // add("integrate", Reads<Velocity>{}, Writes<Position>{}, [](Registry& r) { ... });
  template <class... R, class... W>
  Status add(std::string name, Reads<R...>, Writes<W...>, std::function<void(Registry&)> fn) {
    return add_system(SystemDesc{
        std::move(name), {component_id<R>()...}, {component_id<W>()...}, std::move(fn),
        [](Registry& r) {
          (static_cast<void>(r.storage<R>()), ...);
          (static_cast<void>(r.storage<W>()), ...);
        }});
  }

  // Validates and appends a system; on error nothing is added.
  Status add_system(SystemDesc desc);

  [[nodiscard]] std::uint32_t size() const { return static_cast<std::uint32_t>(systems_.size()); }
  [[nodiscard]] const std::string& name(std::uint32_t system) const;
  // Earlier systems that `system` waits for (ascending).
  [[nodiscard]] const std::vector<std::uint32_t>& dependencies(std::uint32_t system) const;

  // Runs every system once, as a job graph on `jobs`, and waits; re-throws the first failure
  // (in declaration order) after every job finished or was skipped.
  void run(Registry& registry, jobs::JobSystem& jobs);

  // The graph in Graphviz dot form (system names, one edge per dependency).
  [[nodiscard]] std::string to_dot() const;

 private:
  struct System {
    SystemDesc desc;
    std::vector<std::uint32_t> deps;
  };
  std::vector<System> systems_;
};

}  // namespace brume::ecs
