// The ThreadSanitizer build's stand-in for pthread_mutex_clocklock (deploy/sanitize.sh, tsan).
//
// Debian's Fast DDS 2.9 takes its timed mutexes (std::timed_mutex::try_lock_until on the steady
// clock, in every receive, event and discovery thread) with pthread_mutex_clocklock. GCC 12's
// ThreadSanitizer intercepts pthread_mutex_lock, _trylock, _timedlock and _unlock, but not
// _clocklock: it saw those mutexes released and never taken, reported "unlock of an unlocked
// mutex", and lost the order every sample handed through the library carries, so every live DDS
// test reported races that were not there.
//
// Linked into every program of the ThreadSanitizer build only (cmake/FourlegsTargets.cmake) and
// exported from it, this definition comes before libc's for libfastrtps. It takes the lock
// through libc and tells ThreadSanitizer what happened, as its own interceptor for
// pthread_mutex_timedlock does: a try-lock, acquired when the call returns 0.
#include <dlfcn.h>
#include <pthread.h>
#include <sanitizer/tsan_interface.h>

#include <cerrno>
#include <ctime>

namespace {

using ClockLock = int (*)(pthread_mutex_t*, clockid_t, const timespec*);

// libc's pthread_mutex_clocklock, the next definition after this one.
ClockLock libc_clocklock() {
  static const auto real = reinterpret_cast<ClockLock>(dlsym(RTLD_NEXT, "pthread_mutex_clocklock"));
  return real;
}

}  // namespace

extern "C" int pthread_mutex_clocklock(pthread_mutex_t* mutex, clockid_t clock, const timespec* abstime) {
  const ClockLock real = libc_clocklock();
  if (real == nullptr) {
    return ENOSYS;
  }
  __tsan_mutex_pre_lock(mutex, __tsan_mutex_try_lock);
  const int result = real(mutex, clock, abstime);
  __tsan_mutex_post_lock(mutex, result == 0 ? __tsan_mutex_try_lock : __tsan_mutex_try_lock_failed, 0);
  return result;
}
