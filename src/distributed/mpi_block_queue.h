#pragma once
// The MPI implementation of BlockQueue (block_queue.h), internal to the distributed library.

#include <memory>

#include "aerial_lift/distributed/block_queue.h"

namespace aerial_lift {

// Initialises MPI (MPI_Init_thread; rank 0's dispatcher thread needs MPI_THREAD_SERIALIZED).
std::unique_ptr<BlockQueue> makeMpiBlockQueue();

}  // namespace aerial_lift
