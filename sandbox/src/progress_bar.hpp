// ProgressBar: "done / total <unit>, ETA" on one terminal line (plain lines when stderr is not a tty).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace brume::sandbox {

class ProgressBar {
 public:
  explicit ProgressBar(std::uint32_t total, std::string unit = "frames");
  void update(std::uint32_t done);
  void finish();

 private:
  std::uint32_t total_;
  std::string unit_;
  bool tty_;
  std::uint32_t last_printed_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace brume::sandbox
