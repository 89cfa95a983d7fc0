#pragma once
// Fast DDS's shared-memory files (ParticipantOptions::shared_memory), and the ones a crashed
// process leaves behind. Fast DDS 2.9 keeps, in /dev/shm, a segment per participant
// (fastrtps_<16 hex>) with its lock file (..._el), and a port per listening locator
// (fastrtps_port<N>) with its lock files (..._el, ..._sl) and mutex (sem.fastrtps_port<N>_mutex).
// A living owner holds a flock on each lock file, so a lock file nobody holds is a zombie's: what
// `fastdds shm clean` removes, done here in the launcher (no Python tool needed), so a match that
// ends with a killed process leaves nothing in /dev/shm. A port with no lock file at all is one
// whose listener has gone: Fast DDS leaves those even after a clean stop, and they go too.

#include <chrono>
#include <filesystem>

namespace fourlegs::comms {

struct SharedMemoryCleanup {
  int segments = 0;         // zombie participant segments removed
  int ports = 0;            // zombie and orphaned ports removed
  int in_use = 0;           // segments and ports a living process holds (left alone)
  int failed_removals = 0;  // files that could not be removed (named in the log)
};

// Removes every zombie segment and port in `directory` whose lock files are older than
// `min_age` (a lock file younger than that may be one a starting process has made but not
// locked yet). Never touches a file another process holds a lock on.
SharedMemoryCleanup clean_shared_memory(const std::filesystem::path& directory = "/dev/shm",
                                        std::chrono::milliseconds min_age = std::chrono::milliseconds(200));

}  // namespace fourlegs::comms
