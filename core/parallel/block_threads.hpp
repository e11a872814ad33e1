// Threads over a rank's blocks (DESIGN.md, Parallel): every block is given to one thread for the
// whole run, the blocks balanced by their cell counts (the largest first, each to the thread with
// the fewest cells so far). A block's work never depends on which thread does it or on the order
// of the others between two halo fills, so a run gives the same bits at any thread count; sums
// over blocks are taken afterwards in block order (sumOverBlocks), never as the threads finish.
//
// The work of one call runs on `threads` OpenMP threads; each gets a slot 0 .. threads - 1 for the
// scratch it may own (a residual's or a sweep's work arrays). An exception thrown by the work of a
// block is caught, the other blocks' work still runs (as it does on the other threads), and the
// first in block order is thrown again once all have finished: an error names the same block at
// any thread count.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace gustwb::parallel {

class BlockThreads {
 public:
  // One thread: the blocks in order on the calling thread.
  BlockThreads() = default;
  // `threads` >= 1 threads over blocks of the given cell counts (more threads than blocks leave
  // the rest idle).
  BlockThreads(const std::vector<std::size_t>& block_cells, int threads);

  int threads() const { return int(blocks_of_slot_.size() > 0 ? blocks_of_slot_.size() : 1); }
  // The blocks of each slot, in block order.
  const std::vector<std::vector<std::size_t>>& blocksOfSlot() const { return blocks_of_slot_; }
  // work(block, slot) for every block, the blocks of each slot in order.
  void forEach(std::size_t blocks, const std::function<void(std::size_t, int)>& work) const;

 private:
  std::vector<std::vector<std::size_t>> blocks_of_slot_;  // empty: one thread, all blocks
};

// sum over blocks of part(block), computed by the threads and added in block order.
double sumOverBlocks(const BlockThreads& threads, std::size_t blocks,
                     const std::function<double(std::size_t)>& part);

// The threads a machine offers (std::thread::hardware_concurrency, at least 1).
int hardwareThreads();

}  // namespace gustwb::parallel
