#include "huge_page_malloc.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace {

// The mode line reads e.g. "always [madvise] never": the bracketed one is in force.
bool huge_pages_on_request() {
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  return std::getline(mode, line) && line.find("[madvise]") != std::string::npos;
}

}  // namespace

void restart_with_huge_page_malloc(char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string current = tunables ? tunables : "";
  if (current.find("glibc.malloc.hugetlb") != std::string::npos || !huge_pages_on_request()) return;
  const std::string value = current.empty() ? "glibc.malloc.hugetlb=1" : current + ":glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES");  // the restart failed: leave the environment as it was
  if (tunables) setenv("GLIBC_TUNABLES", current.c_str(), 1);
}
