// aborts_with(): runs a callable in a forked child and reports whether it aborted with a given message.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace brume::test {

// BRUME_ASSERT logs to stderr and aborts; the child's stderr is piped back so the test can check
// that the failure names what went wrong. Only call where no other threads are running.
template <class Fn>
bool aborts_with(Fn&& fn, const std::string& expected_substring) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    dup2(fds[1], 2);
    // The test framework's fatal-signal handler must not report from the child: plain abort.
    std::signal(SIGABRT, SIG_DFL);
    std::freopen("/dev/null", "w", stdout);
    fn();
    _exit(0);  // reached only if fn did not abort
  }
  close(fds[1]);
  std::string output;
  char buf[512];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) output.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT &&
         output.find(expected_substring) != std::string::npos;
}

}  // namespace brume::test
