// The ranks of a run (DESIGN.md, Parallel): MPI_COMM_WORLD under mpirun, or one rank when MPI was
// not started (a test, a host program, `gustwb run` without mpirun). The solver's few collective
// operations, all exact (data moved, never summed by MPI), so that the same blocks give the same
// bits at any rank count. Every rank must make the same collective calls in the same order.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace gustwb::parallel {

class Ranks {
 public:
  // The world: every rank of the run; one rank without MPI.
  static const Ranks& world();
  // Always one rank (a solver that is not to be distributed).
  static const Ranks& single();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }

  // Per-block data, each block's filled by its owner: afterwards every rank holds every block's.
  // sizes[b] (the same on every rank) is block b's count of doubles.
  void shareBlocks(const std::vector<int>& owner, std::vector<std::vector<double>>& data) const;
  // The same to rank 0 alone (what it writes: a checkpoint, a wall surface): afterwards rank 0
  // holds every block's and the others none (their own are freed as they are sent); the others'
  // sizes of a block they do not own may be 0 (rank 0's must be the owner's).
  void gatherBlocks(const std::vector<int>& owner, std::vector<std::vector<double>>& data) const;
  // One buffer to each peer and one from each: send[r] goes to rank r, recv[r] (sized by the
  // caller as rank r sends) comes from it; non-blocking, waited for here. Empty ones are skipped.
  void exchange(const std::vector<std::vector<double>>& send,
                std::vector<std::vector<double>>& recv) const;
  // Returns on every rank when all have called it (the files each rank wrote are there).
  void barrier() const;
  // True on every rank if it is on any (a stop request, an error).
  bool any(bool flag) const;
  // Rank 0's values on every rank (each rank sizes `values` the same): a decision rank 0 took
  // from its files, which the others follow.
  void broadcast(std::vector<double>& values) const;
  // Rank 0's text on every rank (the run directory it chose).
  void broadcast(std::string& text) const;
  // Stops every rank of the run (MPI_Abort) with this exit status; never returns.
  [[noreturn]] void abort(int status) const;

  // Wall-clock seconds this rank has spent in the operations above (waiting for the others
  // included): the halo messages (exchange) and the shared block data (shareBlocks,
  // gatherBlocks, barrier, any, broadcast).
  double haloSeconds() const { return halo_seconds_; }
  double sharedSeconds() const { return shared_seconds_; }
  // One value of each rank, in rank order, on every rank.
  std::vector<double> gather(double value) const;

 private:
  Ranks(int rank, int size, bool mpi) : rank_(rank), size_(size), mpi_(mpi) {}
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
  mutable double halo_seconds_ = 0.0, shared_seconds_ = 0.0;
};

// MPI for the lifetime of main: MPI_Init_thread (funnelled: only the main thread calls MPI, the
// block threads never do) when the program was started by mpirun or MPI is otherwise wanted,
// MPI_Finalize at the end.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

 private:
  bool started_ = false;
};

// The owner of each block: the largest first, each to the part (rank or thread) with the fewest
// cells so far, ties to the lower part; the same on every rank.
std::vector<int> balanceBlocks(const std::vector<std::size_t>& block_cells, int parts);

}  // namespace gustwb::parallel
