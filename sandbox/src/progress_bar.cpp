// Terminal progress: redraws one line on a tty; otherwise prints every tenth so CI logs stay short.
#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>
#include <utility>

namespace brume::sandbox {

ProgressBar::ProgressBar(std::uint32_t total, std::string unit)
    : total_(total == 0 ? 1 : total), unit_(std::move(unit)), tty_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(std::uint32_t done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done > 0 ? elapsed / done * (total_ - done) : 0.0;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(static_cast<double>(done) / total_ * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r[%s] %u/%u %s  %.1f s elapsed  ETA %.1f s ", bar.c_str(), done, total_, unit_.c_str(), elapsed,
                 eta);
    std::fflush(stderr);
  } else if (done != last_printed_ && (done == total_ || done >= last_printed_ + (total_ + 9) / 10)) {
    std::fprintf(stderr, "%u/%u %s, %.1f s elapsed, ETA %.1f s\n", done, total_, unit_.c_str(), elapsed, eta);
    last_printed_ = done;
  }
}

void ProgressBar::finish() {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace brume::sandbox
