#include "huge_pages.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#if defined(__linux__)
#include <unistd.h>
#endif

namespace myomesh_cli
{
namespace
{
constexpr const char* Tunable = "glibc.malloc.hugetlb";
}

bool HugePagesRequested()
{
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (!tunables)
  {
    return false;
  }
  const std::string all(tunables);
  const std::string key = std::string(Tunable) + "=";
  const std::size_t at = all.rfind(key); // the last setting counts
  return at != std::string::npos && at + key.size() < all.size() &&
    (all[at + key.size()] == '1' || all[at + key.size()] == '2');
}

bool HugePagesWouldHelp()
{
#if defined(__linux__)
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::string(tunables).find(Tunable) != std::string::npos)
  {
    return false;
  }
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  // "always [madvise] never": the brackets mark the mode in force. With "always" every large
  // mapping gets huge pages already; with "never" none does.
  return std::getline(mode, line) && line.find("[madvise]") != std::string::npos;
#else
  return false;
#endif
}

void RunAgainWithHugePages(char* argv[])
{
#if defined(__linux__)
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  std::string value = std::string(Tunable) + "=1";
  if (tunables && *tunables)
  {
    value = std::string(tunables) + ":" + value;
  }
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
  {
    return;
  }
  // What was written so far must not be written twice, nor lost.
  std::cout.flush();
  std::cerr.flush();
  execv("/proc/self/exe", argv);
  // Still here: the run goes on without huge pages, as it would have.
  if (tunables)
  {
    setenv("GLIBC_TUNABLES", tunables, 1);
  }
  else
  {
    unsetenv("GLIBC_TUNABLES");
  }
#else
  (void)argv;
#endif
}
}
