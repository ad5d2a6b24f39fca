// Background threads at idle priority (see idle_priority.hpp).

#include "indentlab/idle_priority.hpp"

#include <pthread.h>
#include <sched.h>

namespace indentlab {

bool enter_idle_priority() noexcept {
#ifdef SCHED_IDLE
  sched_param none{};
  return pthread_setschedparam(pthread_self(), SCHED_IDLE, &none) == 0;
#else
  return false;
#endif
}

} // namespace indentlab
