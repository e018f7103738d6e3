// SPDX-License-Identifier: MIT
// loamap-fault-proxy --listen PORT --to PORT [--fail SHARE] [--faults LIST] [--seed S] [--hang]:
// an HTTP/1.1 proxy on 127.0.0.1 for the streaming tests (tests/http/streaming-test.sh). Each
// request goes to the server on 127.0.0.1:--to, one connection per request; a share --fail of
// them (every 1/SHARE-th, from a start --seed sets) fails in one of the --faults ways, in turn:
//   drop      close without an answer          reset     close with a TCP reset
//   truncate  half the answer's body, closed   delay     the answer after 1.5 s
//   corrupt   one body byte flipped            500       HTTP 500
//   416       HTTP 416                         norange   the server's 200 for the whole file
// --hang accepts and never answers (a dead server). Only loopback is touched: it binds and
// connects to 127.0.0.1; every socket has a 10 s timeout, so every connection ends. Each
// injected fault is logged on stderr.
#include <loamap/Args.h>
#include <loamap/Result.h>

#include <algorithm>
#include <arpa/inet.h>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <netinet/in.h>
#include <sstream>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace loamap;

namespace {

void timeouts(int fd) {
    timeval tv{10, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
}

bool sendAll(int fd, const std::string &bytes) {
    std::size_t sent = 0;
    while (sent < bytes.size()) {
        const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n <= 0) return false;
        sent += std::size_t(n);
    }
    return true;
}

// The request head (up to the blank line), at most 64 KB; empty on a broken connection.
std::string readHead(int fd) {
    std::string head;
    char c[4096];
    while (head.find("\r\n\r\n") == std::string::npos && head.size() < 65536) {
        const ssize_t n = ::recv(fd, c, sizeof c, 0);
        if (n <= 0) return {};
        head.append(c, std::size_t(n));
    }
    return head;
}

// The request for the server: one per connection, optionally without its Range header.
std::string rewrite(const std::string &head, bool dropRange) {
    std::istringstream in(head.substr(0, head.find("\r\n\r\n")));
    std::string line, out;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::string lower = line;
        std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
        if (lower.rfind("connection:", 0) == 0) continue;
        if (dropRange && lower.rfind("range:", 0) == 0) continue;
        out += line + "\r\n";
    }
    return out + "Connection: close\r\n\r\n";
}

// The server's whole answer to `request`; empty when it could not be had.
std::string ask(int port, const std::string &request) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) return {};
    timeouts(fd);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(std::uint16_t(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    std::string answer;
    if (::connect(fd, reinterpret_cast<sockaddr *>(&a), sizeof a) == 0 && sendAll(fd, request)) {
        char c[65536];
        for (ssize_t n; (n = ::recv(fd, c, sizeof c, 0)) > 0;)
            answer.append(c, std::size_t(n));
    }
    ::close(fd);
    return answer;
}

struct Proxy {
    int to = 0;
    double share = 0.1;
    std::vector<std::string> faults;
    bool hang = false;
    std::mutex mutex;
    long phase = 0;       // from --seed: which of the first requests fails
    std::size_t next = 0; // the fault the next failing request gets
    std::atomic<long> requests{0}, failed{0};

    // Every (1 / share)-th request fails, exactly that share, from a seeded start.
    std::string fate() {
        std::lock_guard lock(mutex);
        const long every = std::max(1L, std::lround(1.0 / std::max(share, 1e-6)));
        if (faults.empty() || (requests + phase) % every != 0) return {};
        const std::string f = faults[next++ % faults.size()];
        std::fprintf(stderr, "loamap-fault-proxy: request %ld: %s\n", long(requests), f.c_str());
        return f;
    }

    void serve(int fd) {
        timeouts(fd);
        if (hang) { // read the request, answer nothing until the client gives up
            char c[4096];
            while (::recv(fd, c, sizeof c, 0) > 0) {
            }
            ::close(fd);
            return;
        }
        const std::string head = readHead(fd);
        if (head.empty()) return (void)::close(fd);
        ++requests;
        const std::string f = fate();
        if (!f.empty()) ++failed;
        if (f == "drop") return (void)::close(fd);
        if (f == "reset") {
            linger l{1, 0};
            setsockopt(fd, SOL_SOCKET, SO_LINGER, &l, sizeof l);
            return (void)::close(fd);
        }
        if (f == "500" || f == "416") {
            const std::string body = f == "500" ? "injected failure\n" : "injected 416\n";
            sendAll(fd, "HTTP/1.1 " + f +
                            (f == "500" ? " Internal Server Error" : " Range Not Satisfiable") +
                            "\r\nContent-Length: " + std::to_string(body.size()) +
                            "\r\nConnection: close\r\n\r\n" + body);
            return (void)::close(fd);
        }
        std::string answer = ask(to, rewrite(head, f == "norange"));
        const std::size_t body = answer.find("\r\n\r\n");
        if (f == "delay") std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        if (f == "truncate" && body != std::string::npos)
            answer.resize(body + 4 + (answer.size() - body - 4) / 2);
        if (f == "corrupt" && body != std::string::npos && answer.size() > body + 4)
            answer[body + 4 + (answer.size() - body - 4) / 2] ^= 0x5A;
        sendAll(fd, answer);
        ::close(fd);
    }
};

Result<int> run(int argc, char **argv) {
    auto args =
        tools::Args::parse(argc, argv, {"listen", "to", "fail", "faults", "seed"}, {"hang"});
    if (!args) return tl::unexpected(args.error());
    const auto listen = args->integer("listen", 0), to = args->integer("to", 0),
               seed = args->integer("seed", 1);
    for (const auto *r : {&listen, &to, &seed})
        if (!*r) return tl::unexpected(r->error());
    if (*listen <= 0 || *listen > 65535 || (*to <= 0 && !args->has("hang")) || *to > 65535)
        return fail(ErrorCode::InvalidArgument, "--listen PORT and --to PORT (1..65535)");
    Proxy p;
    p.to = int(*to), p.hang = args->has("hang"), p.phase = long(*seed);
    p.share = std::stod(args->get("fail").value_or("0.1"));
    std::stringstream list(
        args->get("faults").value_or("drop,reset,truncate,delay,corrupt,500,416,norange"));
    for (std::string f; std::getline(list, f, ',');)
        if (!f.empty()) p.faults.push_back(f);
    const int server = ::socket(AF_INET, SOCK_STREAM, 0);
    const int yes = 1;
    setsockopt(server, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(std::uint16_t(*listen));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK); // loopback only
    if (server < 0 || ::bind(server, reinterpret_cast<sockaddr *>(&a), sizeof a) != 0 ||
        ::listen(server, 64) != 0)
        return fail(ErrorCode::Io, "cannot listen on 127.0.0.1:" + std::to_string(*listen) + ": " +
                                       std::strerror(errno));
    std::fprintf(stderr, "loamap-fault-proxy: 127.0.0.1:%ld -> 127.0.0.1:%ld, %.0f %% failing\n",
                 long(*listen), long(*to), 100.0 * p.share);
    for (;;) {
        const int fd = ::accept(server, nullptr, nullptr);
        if (fd < 0) continue;
        std::thread([&p, fd] { p.serve(fd); }).detach();
    }
}

} // namespace

int main(int argc, char **argv) { return tools::runTool("loamap-fault-proxy", run, argc, argv); }
