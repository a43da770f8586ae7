// Waiting for a child process with a time limit. verify (spin, cc, pan) and
// render (dot) start children that must not outlive their limit.
#pragma once

#include <sys/types.h>

namespace setplay::cli {

enum class ChildWait { exited, timed_out, lost };

// Waits for `pid` to end, at most `seconds` (0 or less: no limit), and stores
// its wait status. A child still running then gets SIGKILL sent to
// `kill_target` (the pid, or minus a process group to stop the whole group)
// and is reaped. `lost`: waitpid failed for another reason than EINTR.
ChildWait wait_for_child(pid_t pid, int& status, double seconds, pid_t kill_target);

}  // namespace setplay::cli
