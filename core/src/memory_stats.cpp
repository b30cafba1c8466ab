#include "replan/memory_stats.h"

#include "engine/prefault_allocator.h"

namespace replan {
size_t engineMappedBytes() { return search::mappedBytes().load(std::memory_order_relaxed); }
}  // namespace replan
