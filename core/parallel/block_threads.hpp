// A rank's blocks over its threads (DESIGN.md, Parallel). The blocks are owned by ranks (each
// block by one for the whole run, balanced by cells: balanceBlocks) and a rank's blocks are spread
// over its threads the same way. A block's work never depends on which rank or thread does it or
// on the order of the others between two halo fills, so a run gives the same bits at any rank and
// thread count; sums over blocks are taken afterwards in block order (sumOverBlocks), never as the
// ranks or threads finish.
//
// The work of one call runs on the rank's `threads` OpenMP threads; each gets a slot 0 .. threads
// - 1 for the scratch it may own (a residual's or a sweep's work arrays). An exception thrown by
// the work of a block is caught, the other blocks' work still runs (as it does on the other
// threads), and the first in block order is thrown again once all have finished: an error names
// the same block at any thread count.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "parallel/ranks.hpp"

namespace gustwb::parallel {

class BlockThreads {
 public:
  // One rank, one thread: the blocks in order on the calling thread.
  BlockThreads() = default;
  // This rank's blocks over `threads` >= 1 threads. owner: the rank of each block (empty: all
  // this rank's). More threads than blocks leave the rest idle.
  BlockThreads(const std::vector<std::size_t>& block_cells, int threads,
               const Ranks& ranks = Ranks::single(), std::vector<int> owner = {});

  int threads() const { return threads_; }
  const Ranks& ranks() const { return *ranks_; }
  // The rank of each block (empty: one rank holds all).
  const std::vector<int>& owner() const { return owner_; }
  bool owns(std::size_t block) const { return owner_.empty() || owner_[block] == ranks_->rank(); }
  // This rank's blocks of each slot, in block order (with one thread and one rank: empty, and
  // every block is the slot's).
  const std::vector<std::vector<std::size_t>>& blocksOfSlot() const { return blocks_of_slot_; }
  // work(block, slot) for every block of this rank, the blocks of each slot in order.
  void forEach(std::size_t blocks, const std::function<void(std::size_t, int)>& work) const;

 private:
  int threads_ = 1;
  const Ranks* ranks_ = &Ranks::single();
  std::vector<int> owner_;
  std::vector<std::vector<std::size_t>> blocks_of_slot_;  // empty: one thread, all blocks
};

// The thread slot of every block on its rank, as each rank's BlockThreads assigns them (its blocks
// balanced by cells over its threads); owner empty: one rank holds all.
std::vector<int> threadSlots(const std::vector<std::size_t>& block_cells, int threads,
                             const std::vector<int>& owner);

// sum over all blocks of part(block): each rank's blocks by its threads, every block's part
// shared with every rank, added in block order.
double sumOverBlocks(const BlockThreads& threads, std::size_t blocks,
                     const std::function<double(std::size_t)>& part);

}  // namespace gustwb::parallel
