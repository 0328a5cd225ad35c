#include "plots.h"

#include <cstdio>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

namespace app {

void make_plots(const std::string &dir) {
  const char *const python = "/usr/bin/python3", *const script = WEDGE_PLOT_SCRIPT;
  if (!std::filesystem::exists(python) || !std::filesystem::exists(script)) {
    std::printf("plots skipped: %s or %s not found\n", python, script);
    return;
  }
  std::fflush(stdout);
  // Without a shell: the folder's name is passed as it is.
  const pid_t child = ::fork();
  if (child == 0) {
    ::execl(python, python, script, dir.c_str(), static_cast<char *>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) != child) {
    std::printf("warning: the plots could not be made (fork failed)\n");
    return;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code != 0 && code != 77) // 77: skipped, the script said why
    std::printf("warning: %s %s %s failed (exit %d): no plots\n", python, script, dir.c_str(), code);
}

} // namespace app
