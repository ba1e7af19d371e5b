#include "core/stop_request.hpp"

#include <atomic>

namespace formsim {

namespace {

// One pointer, read by many threads while written rarely (once per run): an atomic, so a
// query installed by one thread is seen whole by the others.
std::atomic<StopQuery> g_query{nullptr};

}  // namespace

StopQuery setStopQuery(StopQuery query) { return g_query.exchange(query); }

bool stopRequested() {
  const StopQuery q = g_query.load(std::memory_order_relaxed);
  return q != nullptr && q();
}

}  // namespace formsim
