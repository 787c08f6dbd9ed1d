#include "huge_pages.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>

#if defined(__linux__)
#include <sys/auxv.h>
#include <unistd.h>
#endif

namespace myomesh_cli
{
namespace
{
constexpr const char* Tunable = "glibc.malloc.hugetlb";
// Set in the environment of the restarted run: one restart at most, whatever glibc does with
// the tunable (in secure mode it drops it, and the run would otherwise restart forever).
constexpr const char* Restarted = "MYOMESH_HUGE_PAGES_RESTARTED";

std::optional<std::string> Environment(const char* name)
{
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

// The value GLIBC_TUNABLES gives the tunable, as glibc reads it (the last setting counts,
// numbers in C's notation), or nullopt where it is not named.
std::optional<long> TunableValue()
{
  const std::optional<std::string> all = Environment("GLIBC_TUNABLES");
  if (!all)
  {
    return std::nullopt;
  }
  std::optional<long> found;
  std::size_t start = 0;
  while (start <= all->size())
  {
    const std::size_t end = std::min(all->find(':', start), all->size());
    const std::string item = all->substr(start, end - start);
    const std::size_t equals = item.find('=');
    if (equals != std::string::npos && item.compare(0, equals, Tunable) == 0)
    {
      const std::string text = item.substr(equals + 1);
      char* rest = nullptr;
      const long value = std::strtol(text.c_str(), &rest, 0);
      found = rest && *rest == '\0' && !text.empty() ? value : -1;
    }
    start = end + 1;
  }
  return found;
}
}

bool HugePagesRequested()
{
  const std::optional<long> value = TunableValue();
  return value && (*value == 1 || *value == 2);
}

bool HugePagesWouldHelp()
{
#if defined(__linux__)
  if (TunableValue() || Environment(Restarted) || getauxval(AT_SECURE) != 0)
  {
    return false;
  }
  // Started through the dynamic loader (ld-linux.so myomesh ...), /proc/self/exe is the loader,
  // which would take the first argument for the program.
  std::error_code ec;
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe", ec).filename().string();
  if (ec || exe.rfind("ld-", 0) == 0)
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
  const std::optional<std::string> tunables = Environment("GLIBC_TUNABLES");
  std::string value = std::string(Tunable) + "=1";
  if (tunables && !tunables->empty())
  {
    value = *tunables + ":" + value;
  }
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0 || setenv(Restarted, "1", 1) != 0)
  {
    return;
  }
  // Nothing written so far may be lost or written twice.
  std::cout.flush();
  execv("/proc/self/exe", argv);
  // Still here (no /proc, or the exec refused): the run goes on without huge pages.
  if (tunables)
  {
    setenv("GLIBC_TUNABLES", tunables->c_str(), 1);
  }
  else
  {
    unsetenv("GLIBC_TUNABLES");
  }
  unsetenv(Restarted);
#else
  (void)argv;
#endif
}
}
