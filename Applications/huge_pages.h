// Transparent huge pages for a large run of the myomesh tool.
//
// Where the kernel gives huge pages only to memory that asks for them
// (/sys/kernel/mm/transparent_hugepage/enabled is "madvise", as on Debian), glibc's malloc asks
// when the process starts with GLIBC_TUNABLES=glibc.malloc.hugetlb=1, and only then: the tunable
// is read once, at start-up. So the tool, once it knows its input is large, runs itself again
// under it. Measured: a quarter as many minor page faults (the shared ico-xl 75 000 -> 19 000)
// and 5-18 % less wall time from 30 000 input triangles up, for a peak 2-18 MB higher; the
// meshes are the same bytes.
#pragma once

namespace myomesh_cli
{
// Whether asking would change anything: the kernel's mode is "madvise", GLIBC_TUNABLES does not
// name the tunable (a user's setting, 0 included, stands), this run is not a restarted one, and
// the process is not in secure mode (setuid, where glibc ignores the tunables).
bool HugePagesWouldHelp();

// Whether GLIBC_TUNABLES sets the tunable to 1 or 2, as glibc reads it (the last setting
// counts). That is what the environment asks; a glibc before 2.35 does not know the tunable.
bool HugePagesRequested();

// Replaces the process image by `argv` (main's, unchanged) started with the tunable added to
// GLIBC_TUNABLES. Returns only when that fails; the run then goes on as it is.
void RunAgainWithHugePages(char* argv[]);
}
