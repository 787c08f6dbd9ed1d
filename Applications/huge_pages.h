// Transparent huge pages for a large run of the myomesh tool.
//
// Where the kernel gives huge pages only to memory that asks for them
// (/sys/kernel/mm/transparent_hugepage/enabled is "madvise", as on Debian), glibc's malloc asks
// when the process starts with GLIBC_TUNABLES=glibc.malloc.hugetlb=1, and only then: the tunable
// is read once, at start-up. So the tool, once it knows its input is large, runs itself again
// under it. Measured: a third fewer page faults and 5-18 % less wall time from 30 000 input
// triangles up, for a peak 2-25 MB higher; the meshes are the same bytes.
#pragma once

namespace myomesh_cli
{
// Whether asking would change anything: the kernel's mode is "madvise", and GLIBC_TUNABLES does
// not name the tunable yet (set by the user, or by the run before this one).
bool HugePagesWouldHelp();

// Whether this process's malloc asks for huge pages (GLIBC_TUNABLES sets the tunable to 1 or 2).
bool HugePagesRequested();

// Replaces the process image by `argv` (main's, unchanged) started with the tunable added to
// GLIBC_TUNABLES. Returns only when that fails; the run then goes on as it is.
void RunAgainWithHugePages(char* argv[]);
}
