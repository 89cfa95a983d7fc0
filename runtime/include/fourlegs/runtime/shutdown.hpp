#pragma once
// SIGINT / SIGTERM turn into a flag that main loops poll or wait on, so every process can
// leave its loop, destroy its DDS entities and exit cleanly within a second.

#include <chrono>

namespace fourlegs::runtime {

// Installs the handlers once; safe to call again.
void install_shutdown_handlers();
bool shutdown_requested();
void request_shutdown();
// Sleeps up to `duration`; returns true early (and at once) when shutdown is requested.
bool wait_for_shutdown(std::chrono::milliseconds duration);
// Ties this process's life to its parent's (the launcher): if the parent dies, we get SIGTERM.
void exit_with_parent();

}  // namespace fourlegs::runtime
