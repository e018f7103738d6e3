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

// The bytes of an exchange, once every rank is in it (after the sizes): MPI_Waitall, which
// keeps the transfers progressing (a rank that sleeps between tests stalls them: measured
// 0.17 s slower over a pack of the 23k extract).
void waitAll(std::vector<MPI_Request> &requests, const char *what) {
    check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE), what);
}

// MPI counts are int: messages travel in pieces of at most 1 GiB.
constexpr std::uint64_t kPiece = std::uint64_t(1) << 30;

} // namespace

struct MpiSplit::Node {
    MPI_Comm comm = MPI_COMM_NULL;
    MPI_Win window = MPI_WIN_NULL;
    int rank = 0;
    std::uint64_t *counter = nullptr; // in node rank 0's part of the window
};

MpiSplit::MpiSplit(int *argc, char ***argv) {
    int provided = 0;
    check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    // Errors come back as codes (check() turns them into exceptions) instead of aborting.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &mRank);
    MPI_Comm_size(MPI_COMM_WORLD, &mSize);
    mGroupOf.resize(std::size_t(mSize));
    for (int r = 0; r < mSize; ++r)
        mGroupOf[std::size_t(r)] = r;
    // LOAMAP_SPLIT_NODE_COUNTER=0 on any rank: no node shares a counter, every rank is a group
    // of its own (a static deal; each rank keeps its own lines: keepOwnLinework), as on a
    // cluster of one rank per node.
    const char *counter = std::getenv("LOAMAP_SPLIT_NODE_COUNTER");
    int noCounter = counter && *counter == '0', anyNoCounter = 0;
    MPI_Allreduce(&noCounter, &anyNoCounter, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    auto node = std::make_unique<Node>();
    if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, mRank, MPI_INFO_NULL,
                            &node->comm) != MPI_SUCCESS)
        return;
    MPI_Comm_size(node->comm, &mNodeRanks);
    MPI_Comm_rank(node->comm, &node->rank);
    if (anyNoCounter) {
        MPI_Comm_free(&node->comm);
        return;
    }
    // The node's counter: 8 bytes in node rank 0's part of a shared window. Whether every rank
    // made its window is agreed on, so the ranks share work all together or not at all.
    void *base = nullptr;
    int made = MPI_Win_allocate_shared(node->rank == 0 ? 64 : 0, 1, MPI_INFO_NULL, node->comm,
                                       &base, &node->window) == MPI_SUCCESS;
    if (made) {
        MPI_Aint bytes = 0;
        int unit = 0;
        void *at = nullptr;
        made = MPI_Win_shared_query(node->window, 0, &bytes, &unit, &at) == MPI_SUCCESS &&
               bytes >= 8 && at;
        node->counter = static_cast<std::uint64_t *>(at);
        made = made && MPI_Win_lock_all(MPI_MODE_NOCHECK, node->window) == MPI_SUCCESS;
    }
    int all = 0;
    MPI_Allreduce(&made, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    // Nodes are numbered in the order of their lowest rank (node rank 0: split by world rank).
    int leader = node->rank == 0 ? mRank : -1;
    MPI_Bcast(&leader, 1, MPI_INT, 0, node->comm);
    std::vector<int> leaders(std::size_t(mSize), 0);
    MPI_Allgather(&leader, 1, MPI_INT, leaders.data(), 1, MPI_INT, MPI_COMM_WORLD);
    if (!all) {
        if (made) MPI_Win_unlock_all(node->window);
        if (node->window != MPI_WIN_NULL) MPI_Win_free(&node->window);
        MPI_Comm_free(&node->comm);
        return;
    }
    std::vector<int> sorted = leaders;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (int r = 0; r < mSize; ++r)
        mGroupOf[std::size_t(r)] =
            int(std::lower_bound(sorted.begin(), sorted.end(), leaders[std::size_t(r)]) -
                sorted.begin());
    mNode = std::move(node);
}

MpiSplit::~MpiSplit() {
    if (mNode) {
        MPI_Win_unlock_all(mNode->window);
        MPI_Win_free(&mNode->window);
        MPI_Comm_free(&mNode->comm);
    }
    MPI_Finalize();
}

int MpiSplit::groups() const {
    return mGroupOf.empty() ? mSize : *std::max_element(mGroupOf.begin(), mGroupOf.end()) + 1;
}

int MpiSplit::groupOf(int rank) const {
    return rank >= 0 && rank < mSize ? mGroupOf[std::size_t(rank)] : rank;
}

void MpiSplit::startShared() const {
    if (!mNode) return Split::startShared();
    // Every rank of the node has left the last map's counter: each finished taking before it
    // joined that map's exchange, and node rank 0 is past it. So: reset, then meet.
    if (mNode->rank == 0) __atomic_store_n(mNode->counter, std::uint64_t(0), __ATOMIC_SEQ_CST);
    check(MPI_Win_sync(mNode->window), "MPI_Win_sync");
    MPI_Request request;
    check(MPI_Ibarrier(mNode->comm, &request), "MPI_Ibarrier");
    waitPolitely(request, "MPI_Ibarrier");
    check(MPI_Win_sync(mNode->window), "MPI_Win_sync");
}

std::uint64_t MpiSplit::takeShared() const {
    if (!mNode) return Split::takeShared();
    return __atomic_fetch_add(mNode->counter, std::uint64_t(1), __ATOMIC_RELAXED);
}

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
    // Sizes first (where the ranks wait for each other), then every rank's bytes broadcast
    // straight into their slot, in pieces of at most kPiece: no staging copy, so an exchange
    // holds each result once.
    std::vector<std::uint64_t> sizes(static_cast<std::size_t>(mSize), 0);
    const std::uint64_t mySize = mine.size();
    MPI_Request request;
    check(MPI_Iallgather(&mySize, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD,
                         &request),
          "MPI_Iallgather");
    waitPolitely(request, "MPI_Iallgather");
    std::vector<std::vector<std::uint8_t>> all(static_cast<std::size_t>(mSize));
    all[std::size_t(mRank)] = std::move(mine);
    std::vector<MPI_Request> requests;
    for (int r = 0; r < mSize; ++r) {
        std::vector<std::uint8_t> &slot = all[std::size_t(r)];
        slot.resize(sizes[std::size_t(r)]);
        for (std::uint64_t at = 0; at < slot.size(); at += kPiece) {
            requests.emplace_back();
            check(MPI_Ibcast(slot.data() + at, int(std::min(kPiece, slot.size() - at)), MPI_BYTE, r,
                             MPI_COMM_WORLD, &requests.back()),
                  "MPI_Ibcast");
        }
    }
    waitAll(requests, "MPI_Ibcast");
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
    // Point to point, from each outgoing buffer straight into each incoming one, in pieces of
    // at most kPiece (the piece index is the tag).
    std::vector<std::vector<std::uint8_t>> got(n);
    got[std::size_t(mRank)] = std::move(perRank[std::size_t(mRank)]);
    std::vector<MPI_Request> requests;
    for (std::size_t r = 0; r < n; ++r) {
        if (int(r) == mRank) continue;
        got[r].resize(recvSizes[r]);
        for (std::uint64_t at = 0, piece = 0; at < got[r].size(); at += kPiece, ++piece) {
            requests.emplace_back();
            check(MPI_Irecv(got[r].data() + at, int(std::min(kPiece, got[r].size() - at)), MPI_BYTE,
                            int(r), int(piece), MPI_COMM_WORLD, &requests.back()),
                  "MPI_Irecv");
        }
    }
    for (std::size_t r = 0; r < n; ++r) {
        if (int(r) == mRank) continue;
        const std::vector<std::uint8_t> &out = perRank[r];
        for (std::uint64_t at = 0, piece = 0; at < out.size(); at += kPiece, ++piece) {
            requests.emplace_back();
            check(MPI_Isend(out.data() + at, int(std::min(kPiece, out.size() - at)), MPI_BYTE,
                            int(r), int(piece), MPI_COMM_WORLD, &requests.back()),
                  "MPI_Isend");
        }
    }
    waitAll(requests, "MPI_Isend/MPI_Irecv");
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
