#pragma once
// Hands the blocks of a survey (blocks/block_plan.h) to the processes that work on them, each the
// next block as soon as it is free (a survey has more blocks than processes, and blocks differ in
// cost). Without MPI one process works through the list. Under mpirun (Open MPI's `mpirun -np N
// aerial_lift ...`, or any launcher that sets the PMI environment) rank 0 keeps the list and also
// works on it: a dispatcher thread of rank 0 answers the other ranks' requests, each request
// carrying the outcome of the block that rank finished. Rank 0 then joins the blocks; MPI ends
// (MPI_Finalize) before the join, so that the engine is only used for the distribution.

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace aerial_lift {

class BlockQueue {
 public:
  virtual ~BlockQueue() = default;
  // Whether this process prepares the run and joins the blocks (rank 0; the only process without MPI).
  virtual bool leads() const = 0;
  // This process's rank and the number of processes.
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // The leader hands over the blocks to do (every process calls it; the others' `blocks` are ignored).
  // `cancelled`: the leader could not prepare the run; every process returns false and stops.
  virtual bool start(const std::vector<int>& blocks, bool cancelled = false) = 0;
  // The next block for this process, or -1 when none is left.
  virtual int next() = 0;
  // The outcome of the block `next` gave this process: empty `failure` = done.
  virtual void finished(int block, const std::string& failure) = 0;
  // Once `next` gave -1: waits for every process's blocks; the leader gets every failed block with
  // its message (the others get nothing).
  virtual std::map<int, std::string> wait() = 0;
};

// True when this process was started by an MPI launcher.
bool launchedByMpi();
// The number of this launch's processes on this machine (1 without MPI), to share its cores.
int processesOnThisMachine();

// The MPI queue under an MPI launcher, else the single-process one.
std::unique_ptr<BlockQueue> makeBlockQueue();

}  // namespace aerial_lift
