// Bytes the planners' engines hold in whole-grid arrays mapped directly from
// the kernel (engine/prefault_allocator.h), which malloc statistics do not see.
#pragma once

#include <cstddef>

namespace replan {
size_t engineMappedBytes();
}  // namespace replan
