#pragma once
// What `stylrun --serve` leaves behind when it is stopped (SIGTERM, SIGINT, SIGHUP): nothing. A
// thread of its own takes those signals (they are blocked in every other thread, and in children
// until they start); it waits for a replacement of the style file under way to end, kills the
// process group of every child running (stylfit, and anything it started), removes the fits'
// temporary folders and stylc's temporaries, and then ends the process by the same signal.
#include <functional>
#include <string>
#include <sys/types.h>

namespace stylrun::live {

// Blocks the three signals in the calling thread (call it before any other thread starts, so
// that every thread inherits the mask) and starts the thread that handles them.
void handle_termination_signals();

// While registered, a child's process group is killed and a folder removed on termination.
// `spawn` starts a child as the leader of a group of its own and returns its id (or -1); it runs
// with the registry held, so that no signal is handled between the start and the registration.
pid_t start_registered_child(const std::function<pid_t()>& spawn);
void unregister_child_group(pid_t group);
void register_temporary_folder(const std::string& path);
void unregister_temporary_folder(const std::string& path);

}  // namespace stylrun::live
