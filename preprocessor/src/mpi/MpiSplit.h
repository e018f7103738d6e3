// SPDX-License-Identifier: MIT
// The ranks of MPI_COMM_WORLD as a Split (issue 16). The only file that includes <mpi.h>.
#pragma once

#include "split/Split.h"

#include <cstdint>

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
    /** Ends every rank of the job with `code` (MPI_Abort). */
    [[noreturn]] void abort(int code) const;
    /** Each rank's value, on every rank. */
    std::vector<double> gatherValue(double value) const;

  private:
    int mRank = 0, mSize = 1, mNodeRanks = 1;
};

} // namespace loamap::prep
