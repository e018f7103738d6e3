// SPDX-License-Identifier: MIT
// The ranks of MPI_COMM_WORLD as a Split. The only file that includes <mpi.h>.
#pragma once

#include "split/Split.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace loamap::prep {

class MpiSplit final : public Split {
  public:
    /** MPI_Init_thread (funneled: worker threads compute, only the calling thread talks). */
    MpiSplit(int *argc, char ***argv);
    ~MpiSplit() override; ///< MPI_Finalize
    MpiSplit(const MpiSplit &) = delete;
    MpiSplit &operator=(const MpiSplit &) = delete;

    int rank() const override { return mRank; }
    int size() const override { return mSize; }
    /** The sizes by MPI_Iallgather, then each rank's bytes by MPI_Ibcast straight into their
     *  slot, in pieces of at most 1 GiB (int counts). */
    std::vector<std::vector<std::uint8_t>> allGather(std::vector<std::uint8_t> mine) const override;
    /** The sizes by MPI_Ialltoall, then point to point (MPI_Isend/MPI_Irecv) between the
     *  buffers, in pieces like allGather. */
    std::vector<std::vector<std::uint8_t>>
    allToAll(std::vector<std::vector<std::uint8_t>> perRank) const override;
    /** Ranks on this node (MPI_COMM_TYPE_SHARED): the default thread count divides the cores. */
    int ranksOnNode() const { return mNodeRanks; }
    /** A node's ranks share work: their counter lives in a shared-memory window
     *  (MPI_Win_allocate_shared) and is taken with an atomic add, no MPI call, from any thread.
     *  Where the window cannot be made, every rank is a group of its own. */
    int groups() const override;
    int groupOf(int rank) const override;
    void startShared() const override;
    std::uint64_t takeShared() const override;
    /** Ends every rank of the job with `code` (MPI_Abort). */
    [[noreturn]] void abort(int code) const;
    /** Each rank's value, on every rank. */
    std::vector<double> gatherValue(double value) const;

  private:
    int mRank = 0, mSize = 1, mNodeRanks = 1;
    struct Node; ///< this node's communicator and the window of its counter (<mpi.h> types)
    std::unique_ptr<Node> mNode; ///< null: no sharing
    std::vector<int> mGroupOf;   ///< each rank's node, numbered in the order of their lowest rank
};

} // namespace loamap::prep
