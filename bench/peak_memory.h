#pragma once
// Peak resident set size of this process, from /proc/self/status (VmHWM), in MB.
#include <fstream>
#include <string>

inline double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kb = 0.0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(4096, '\n');
  }
  return 0.0;
}
