// SPDX-License-Identifier: MIT
// loamap-pack-mpi: loamap-pack's options and output on the ranks of an MPI job,
//   mpirun -np N loamap-pack-mpi city.osm.pbf -o city.loapack
// Every rank reads the input and runs the same pipeline; each map stage's items are computed by
// their owner rank and shared (split/Split.h); rank 0 writes the pack, byte-identical to
// loamap-pack's.
#include "cli/PackCommand.h"
#include "diag/RssPeaks.h"
#include "features/scene.h"
#include "mpi/MpiSplit.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <sys/resource.h>
#include <thread>

using namespace loamap;

namespace {

constexpr const char *kTool = "loamap-pack-mpi";

// A rank that fails alone would leave the others waiting in the next exchange: it ends the job
// (MPI_Abort; mpirun exits non-zero). Rank 0 never writes the pack before every stage is done,
// so no partial pack is left. Most failures (bad input, bad options) happen on every rank at
// once: the other ranks wait a moment so that rank 0's message is the one the user reads and
// its abort ends them quietly.
[[noreturn]] void failRank(const prep::MpiSplit &split, const std::string &message) {
    if (split.rank() != 0) std::this_thread::sleep_for(std::chrono::seconds(2));
    if (split.rank() == 0)
        std::fprintf(stderr, "%s: error: %s\n", kTool, message.c_str());
    else
        std::fprintf(stderr, "%s: rank %d: error: %s\n", kTool, split.rank(), message.c_str());
    std::fflush(stderr);
    split.abort(1);
}

double peakRssMiB() {
    if (prep::peaks::enabled()) return prep::peaks::runMiB(); // the marks reset ru_maxrss
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0; // kilobytes on Linux
}

} // namespace

int main(int argc, char **argv) {
    std::optional<prep::MpiSplit> split;
    try {
        split.emplace(&argc, &argv);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s: error: cannot start MPI: %s\n", kTool, e.what());
        return 1;
    }
    if (split->size() > prep::ItemMesh::kMaxRanks)
        failRank(*split, "at most " + std::to_string(prep::ItemMesh::kMaxRanks) +
                             " ranks (an item's maker is 16 bits), not " +
                             std::to_string(split->size()));
    auto cmd = prep::parsePackCommand(argc, argv, kTool);
    if (!cmd) failRank(*split, cmd.error().describe());
    if (cmd->help) {
        if (split->rank() == 0) std::fputs(cmd->usage.c_str(), stdout);
        return 0;
    }
    // LOAMAP_SPLIT_LINES=0 (on any rank): every rank keeps every line (Settings::splitLines).
    const char *lines = std::getenv("LOAMAP_SPLIT_LINES");
    for (const double v : split->gatherValue(lines && *lines == '0' ? 0.0 : 1.0))
        if (v == 0.0) cmd->settings.splitLines = false;
    // --threads 0: the node's cores shared by the ranks on it.
    if (cmd->settings.threads == 0)
        cmd->settings.threads = std::max(1, int(std::max(1u, std::thread::hardware_concurrency())) /
                                                split->ranksOnNode());
    Result<int> code = 1;
    try {
        code = prep::runPack(*cmd, *split, kTool);
    } catch (const std::exception &e) {
        failRank(*split, e.what());
    }
    if (!code) failRank(*split, code.error().describe());
    const std::vector<double> rss = split->gatherValue(peakRssMiB());
    const std::vector<double> compute = split->gatherValue(split->times().computeS);
    const std::vector<double> exchange = split->gatherValue(split->times().exchangeS);
    const std::vector<double> own = split->gatherValue(double(split->held().own));
    const std::vector<double> lent = split->gatherValue(double(split->held().lent));
    const std::vector<double> linesKept = split->gatherValue(double(split->heldLines().kept));
    const std::vector<double> linesLent = split->gatherValue(double(split->heldLines().lentAtOnce));
    const std::vector<double> keptVertices =
        split->gatherValue(double(split->heldLines().keptVertices));
    if (split->rank() == 0) {
        std::fprintf(stderr, "  %d ranks, %d threads each; peak RSS per rank (MiB):", split->size(),
                     cmd->settings.threads);
        for (double r : rss)
            std::fprintf(stderr, " %.0f", r);
        std::fputc('\n', stderr);
        // Input sharding: each rank's own footprints, and those lent to it to close its parts.
        std::fprintf(stderr, "  footprints held per rank (own + lent, of %llu):",
                     static_cast<unsigned long long>(split->held().buildings));
        for (std::size_t r = 0; r < own.size(); ++r)
            std::fprintf(stderr, " %.0f + %.0f", own[r], lent[r]);
        std::fputc('\n', stderr);
        // Line sharding: the roads and areas each rank keeps, and the most lent to it at once.
        if (split->heldLines().lines > 0) {
            std::fprintf(stderr, "  lines held per rank (kept + most lent at once, of %llu):",
                         static_cast<unsigned long long>(split->heldLines().lines));
            for (std::size_t r = 0; r < linesKept.size(); ++r)
                std::fprintf(stderr, " %.0f + %.0f", linesKept[r], linesLent[r]);
            std::fprintf(stderr, "\n  their vertices kept per rank (of %llu):",
                         static_cast<unsigned long long>(split->heldLines().vertices));
            for (const double v : keptVertices)
                std::fprintf(stderr, " %.0f", v);
            std::fputc('\n', stderr);
        }
        // Load balance: each rank's time on its own items, and in exchanges (mostly waiting for
        // the slowest rank).
        for (int r = 0; r < split->size(); ++r)
            std::fprintf(stderr, "  rank %d: %.2f s on its items, %.2f s exchanging\n", r,
                         compute[std::size_t(r)], exchange[std::size_t(r)]);
    }
    // LOAMAP_SPLIT_TRACE=1: each map stage's compute and exchange seconds per rank, in call order.
    if (const char *trace = std::getenv("LOAMAP_SPLIT_TRACE"); trace && *trace == '1') {
        const auto &calls = split->callTimes();
        for (std::size_t c = 0; c < calls.size(); ++c) {
            const std::vector<double> t = split->gatherValue(calls[c].computeS);
            const std::vector<double> x = split->gatherValue(calls[c].exchangeS);
            const std::vector<double> d = split->gatherValue(calls[c].decodeS);
            const std::vector<double> p = split->gatherValue(calls[c].peakMiB);
            if (split->rank() != 0) continue;
            std::fprintf(stderr, "  map %zu: compute / exchange (of it decoding) per rank (s):", c);
            for (std::size_t r = 0; r < t.size(); ++r) {
                std::fprintf(stderr, " %.3f / %.3f (%.3f)", t[r], x[r], d[r]);
                if (p[r] > 0.0) std::fprintf(stderr, " %.0f MiB", p[r]);
            }
            std::fputc('\n', stderr);
        }
    }
    // LOAMAP_STAGE_PEAKS=1: each stage's peak RSS per rank and, with the trace, each map's.
    if (prep::peaks::enabled()) {
        const std::vector<prep::peaks::Stage> stages = prep::peaks::stages();
        const std::vector<double> count = split->gatherValue(double(stages.size()));
        const std::size_t n = std::size_t(*std::max_element(count.begin(), count.end()));
        for (std::size_t i = 0; i < n; ++i) {
            const std::vector<double> peak =
                split->gatherValue(i < stages.size() ? stages[i].peakMiB : -1.0);
            if (split->rank() != 0) continue;
            std::fprintf(stderr, "  peak RSS per rank in %s (MiB):",
                         i < stages.size() ? stages[i].name.c_str() : "?");
            for (const double v : peak)
                v < 0.0 ? (void)std::fputs(" -", stderr) : (void)std::fprintf(stderr, " %.0f", v);
            std::fputc('\n', stderr);
        }
    }
    return *code;
}
