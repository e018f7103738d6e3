// SPDX-License-Identifier: MIT
#include "mpi/MpiSplit.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mpi.h>
#include <stdexcept>
#include <string>
#include <thread>

namespace loamap::prep {

namespace {

void check(int code, const char *what) {
    if (code == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING] = {};
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw std::runtime_error(std::string(what) + ": " + std::string(text, std::size_t(length)));
}

// Waits for a request without spinning: a rank that finished its items early would otherwise
// busy-poll inside the collective, and on cores that share a physical core (hyperthreads, most
// cloud vCPUs) that slows the rank still computing (measured here: 30 to 40 % on the slowest
// rank). Backs off from 20 us to 1 ms between tests.
void waitPolitely(MPI_Request &request, const char *what) {
    auto pause = std::chrono::microseconds(20);
    for (;;) {
        int done = 0;
        check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), what);
        if (done) return;
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::microseconds(1000));
    }
}

} // namespace

MpiSplit::MpiSplit(int *argc, char ***argv) {
    int provided = 0;
    check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    // Errors come back as codes (check() turns them into exceptions) instead of aborting.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &mRank);
    MPI_Comm_size(MPI_COMM_WORLD, &mSize);
    MPI_Comm node;
    if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, mRank, MPI_INFO_NULL, &node) ==
        MPI_SUCCESS) {
        MPI_Comm_size(node, &mNodeRanks);
        MPI_Comm_free(&node);
    }
}

MpiSplit::~MpiSplit() { MPI_Finalize(); }

void MpiSplit::abort(int code) const {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::abort(); // MPI_Abort does not return; this keeps [[noreturn]] honest
}

std::vector<std::vector<std::uint8_t>> MpiSplit::allGather(std::vector<std::uint8_t> mine) const {
    // Fault injection for the test that a lost rank ends the run without a pack: the rank named
    // by LOAMAP_MPI_FAIL_RANK dies at its third exchange, as a crashed or killed node would.
    static int exchanges = 0;
    if (const char *fail = std::getenv("LOAMAP_MPI_FAIL_RANK");
        fail && std::atoi(fail) == mRank && ++exchanges == 3) {
        std::fprintf(stderr, "loamap-pack-mpi: rank %d: LOAMAP_MPI_FAIL_RANK: exiting\n", mRank);
        std::fflush(stderr);
        std::_Exit(3);
    }
    // Sizes first, then the bytes in rounds of at most kPiece per rank: MPI counts and
    // displacements are int, so one round's total stays below INT_MAX.
    const std::uint64_t kPiece = std::max<std::uint64_t>(
        1, std::min<std::uint64_t>(std::uint64_t(1) << 30, 0x7FFFFFFFull / std::uint64_t(mSize)));
    std::vector<std::uint64_t> sizes(static_cast<std::size_t>(mSize), 0);
    const std::uint64_t mySize = mine.size();
    MPI_Request request;
    check(MPI_Iallgather(&mySize, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD,
                         &request),
          "MPI_Iallgather");
    waitPolitely(request, "MPI_Iallgather");
    std::vector<std::vector<std::uint8_t>> all(static_cast<std::size_t>(mSize));
    std::uint64_t largest = 0;
    for (int r = 0; r < mSize; ++r) {
        all[std::size_t(r)].resize(sizes[std::size_t(r)]);
        largest = std::max(largest, sizes[std::size_t(r)]);
    }
    std::vector<int> counts(static_cast<std::size_t>(mSize)),
        displs(static_cast<std::size_t>(mSize));
    std::vector<std::uint8_t> round;
    for (std::uint64_t at = 0; at < largest; at += kPiece) {
        int total = 0;
        for (int r = 0; r < mSize; ++r) {
            const std::uint64_t s = sizes[std::size_t(r)];
            counts[std::size_t(r)] = int(s > at ? std::min(kPiece, s - at) : 0);
            displs[std::size_t(r)] = total;
            total += counts[std::size_t(r)];
        }
        round.resize(std::size_t(total));
        const int myCount = counts[std::size_t(mRank)];
        check(MPI_Allgatherv(myCount ? mine.data() + at : nullptr, myCount, MPI_BYTE, round.data(),
                             counts.data(), displs.data(), MPI_BYTE, MPI_COMM_WORLD),
              "MPI_Allgatherv");
        for (int r = 0; r < mSize; ++r)
            if (counts[std::size_t(r)])
                std::copy_n(round.data() + displs[std::size_t(r)], counts[std::size_t(r)],
                            all[std::size_t(r)].data() + at);
    }
    all[std::size_t(mRank)] = std::move(mine);
    return all;
}

std::vector<std::vector<std::uint8_t>>
MpiSplit::allToAll(std::vector<std::vector<std::uint8_t>> perRank) const {
    const std::size_t n = static_cast<std::size_t>(mSize);
    perRank.resize(n);
    std::vector<std::uint64_t> sendSizes(n), recvSizes(n);
    for (std::size_t r = 0; r < n; ++r)
        sendSizes[r] = perRank[r].size();
    MPI_Request request;
    check(MPI_Ialltoall(sendSizes.data(), 1, MPI_UINT64_T, recvSizes.data(), 1, MPI_UINT64_T,
                        MPI_COMM_WORLD, &request),
          "MPI_Ialltoall");
    waitPolitely(request, "MPI_Ialltoall");
    std::vector<std::vector<std::uint8_t>> got(n);
    std::uint64_t largest = 0;
    for (std::size_t r = 0; r < n; ++r) {
        got[r].resize(recvSizes[r]);
        largest = std::max({largest, recvSizes[r], sendSizes[r]});
    }
    // Every rank must run the same number of rounds: agree on the largest message.
    check(MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD),
          "MPI_Allreduce");
    const std::uint64_t piece = std::max<std::uint64_t>(
        1, std::min<std::uint64_t>(std::uint64_t(1) << 30, 0x7FFFFFFFull / std::uint64_t(n)));
    std::vector<int> sendCounts(n), sendDispls(n), recvCounts(n), recvDispls(n);
    std::vector<std::uint8_t> sendRound, recvRound;
    for (std::uint64_t at = 0; at < largest; at += piece) {
        int sendTotal = 0, recvTotal = 0;
        for (std::size_t r = 0; r < n; ++r) {
            sendCounts[r] = int(sendSizes[r] > at ? std::min(piece, sendSizes[r] - at) : 0);
            recvCounts[r] = int(recvSizes[r] > at ? std::min(piece, recvSizes[r] - at) : 0);
            sendDispls[r] = sendTotal, recvDispls[r] = recvTotal;
            sendTotal += sendCounts[r], recvTotal += recvCounts[r];
        }
        sendRound.resize(std::size_t(sendTotal));
        recvRound.resize(std::size_t(recvTotal));
        for (std::size_t r = 0; r < n; ++r)
            if (sendCounts[r])
                std::copy_n(perRank[r].data() + at, sendCounts[r],
                            sendRound.data() + sendDispls[r]);
        check(MPI_Alltoallv(sendRound.data(), sendCounts.data(), sendDispls.data(), MPI_BYTE,
                            recvRound.data(), recvCounts.data(), recvDispls.data(), MPI_BYTE,
                            MPI_COMM_WORLD),
              "MPI_Alltoallv");
        for (std::size_t r = 0; r < n; ++r)
            if (recvCounts[r])
                std::copy_n(recvRound.data() + recvDispls[r], recvCounts[r], got[r].data() + at);
    }
    return got;
}

std::vector<double> MpiSplit::gatherValue(double value) const {
    std::vector<double> all(static_cast<std::size_t>(mSize), 0.0);
    MPI_Request request;
    check(
        MPI_Iallgather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD, &request),
        "MPI_Iallgather");
    waitPolitely(request, "MPI_Iallgather");
    return all;
}

} // namespace loamap::prep
