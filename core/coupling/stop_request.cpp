#include "coupling/stop_request.hpp"

namespace gustwb {

namespace {
// One run at a time in a process (a sweep runs its cases one after the other).
std::atomic<const std::atomic<bool>*> g_request{nullptr};
}  // namespace

bool stopRequested() {
  const std::atomic<bool>* flag = g_request.load();
  return flag && flag->load();
}

ScopedStopRequest::ScopedStopRequest(const std::atomic<bool>* flag)
    : before_(g_request.exchange(flag)) {}

ScopedStopRequest::~ScopedStopRequest() {
  g_request.store(before_);
}

}  // namespace gustwb
