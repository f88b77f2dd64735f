#include "aerial_lift/distributed/block_queue.h"

#include <cstdlib>
#include <deque>

#include "mpi_block_queue.h"

namespace aerial_lift {
namespace {

// One process works through the list.
class LocalBlockQueue : public BlockQueue {
 public:
  bool leads() const override { return true; }
  int rank() const override { return 0; }
  int size() const override { return 1; }
  bool start(const std::vector<int>& blocks, bool cancelled) override {
    blocks_.assign(blocks.begin(), blocks.end());
    return !cancelled;
  }
  int next() override {
    if (blocks_.empty()) return -1;
    const int block = blocks_.front();
    blocks_.pop_front();
    return block;
  }
  void finished(int block, const std::string& failure) override {
    if (!failure.empty()) failures_[block] = failure;
  }
  std::map<int, std::string> wait() override { return failures_; }

 private:
  std::deque<int> blocks_;
  std::map<int, std::string> failures_;
};

int environmentNumber(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : 0;
}

}  // namespace

bool launchedByMpi() {
  // Open MPI's mpirun, and the PMI / PMIx environment of other launchers (srun, hydra).
  return environmentNumber("OMPI_COMM_WORLD_SIZE") > 0 || environmentNumber("PMI_SIZE") > 0 ||
         environmentNumber("PMIX_SIZE") > 0 || std::getenv("PMIX_RANK") != nullptr;
}

int processesOnThisMachine() {
  for (const char* name : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE"})
    if (const int n = environmentNumber(name); n > 0) return n;
  return 1;
}

std::unique_ptr<BlockQueue> makeBlockQueue() {
  if (launchedByMpi()) return makeMpiBlockQueue();
  return std::make_unique<LocalBlockQueue>();
}

}  // namespace aerial_lift
