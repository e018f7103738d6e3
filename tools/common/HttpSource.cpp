// SPDX-License-Identifier: MIT
#include "HttpSource.h"

#include <loamap/FileIo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <curl/curl.h>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace loamap::tools {

namespace {

std::size_t onBody(char *data, std::size_t size, std::size_t count, void *user) {
    auto *out = static_cast<std::vector<std::uint8_t> *>(user);
    const std::size_t n = size * count;
    if (out->size() + n > out->capacity()) return 0; // more than asked for: a broken answer
    out->insert(out->end(), data, data + n);
    return n;
}

struct Reply {
    long status = 0;
    std::string contentRange;
};

std::size_t onHeader(char *data, std::size_t size, std::size_t count, void *user) {
    const std::string line(data, size * count);
    auto *reply = static_cast<Reply *>(user);
    if (line.size() > 14 &&
        (line.compare(0, 14, "Content-Range:") == 0 || line.compare(0, 14, "content-range:") == 0))
        reply->contentRange = line.substr(14);
    return size * count;
}

// "bytes FIRST-LAST/TOTAL" as asked for: the range is exactly [offset, offset + length).
bool rangeIs(const std::string &header, std::uint64_t offset, std::uint64_t length) {
    unsigned long long first = 0, last = 0;
    if (std::sscanf(header.c_str(), " bytes %llu-%llu/", &first, &last) != 2) return false;
    return first == offset && last + 1 == offset + length;
}

class HttpSource final : public pack::ByteSource {
  public:
    HttpSource(std::string url, HttpOptions options)
        : mUrl(std::move(url)), mOptions(std::move(options)) {
        curl_global_init(CURL_GLOBAL_DEFAULT); // reference-counted by libcurl
        for (int i = 0; i < std::max(1, mOptions.connections); ++i)
            mThreads.emplace_back([this] { work(); });
    }
    ~HttpSource() override {
        {
            std::lock_guard lock(mMutex);
            mStop = true;
        }
        mWake.notify_all();
        for (std::thread &t : mThreads)
            t.join();
        for (Request &r : mQueue) // never started: answered all the same, once
            r.done(fail(ErrorCode::Io, "the source was closed", mUrl));
        curl_global_cleanup();
    }

    std::string name() const override { return mUrl; }

    void read(std::uint64_t offset, std::uint64_t length, Done done) override {
        {
            std::lock_guard lock(mMutex);
            if (!mStop) {
                mQueue.push_back({offset, length, std::move(done)});
                mWake.notify_one();
                return;
            }
        }
        done(fail(ErrorCode::Io, "the source was closed", mUrl));
    }

    void discard(std::uint64_t offset, std::uint64_t length) override {
        if (const std::string f = cacheFile(offset, length); !f.empty()) {
            std::error_code ec;
            fs::remove(f, ec);
        }
    }

  private:
    struct Request {
        std::uint64_t offset, length;
        Done done;
    };

    void work() {
        CURL *curl = curl_easy_init();
        for (;;) {
            Request r;
            {
                std::unique_lock lock(mMutex);
                mWake.wait(lock, [this] { return mStop || !mQueue.empty(); });
                if (mStop) break;
                r = std::move(mQueue.front());
                mQueue.pop_front();
            }
            r.done(curl ? fetch(curl, r.offset, r.length)
                        : fail(ErrorCode::Environment, "curl_easy_init failed", mUrl));
        }
        if (curl) curl_easy_cleanup(curl);
    }

    // The cache file of a range, once the pack's header (which names its manifest by CRC) is
    // known: a newer pack at the same URL gets other files.
    std::string cacheFile(std::uint64_t offset, std::uint64_t length) const {
        std::lock_guard lock(mMutex);
        if (mOptions.cacheDir.empty() || mGeneration.empty()) return {};
        return mOptions.cacheDir + "/" + mGeneration + "/" + std::to_string(offset) + "-" +
               std::to_string(length);
    }

    Bytes fetch(CURL *curl, std::uint64_t offset, std::uint64_t length) {
        if (const std::string f = cacheFile(offset, length); !f.empty()) {
            std::ifstream in(f, std::ios::binary);
            std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
            if (in && bytes.size() == length) return bytes; // its CRC is checked by the reader
        }
        Error last{ErrorCode::Io, "no attempt", mUrl};
        double wait = mOptions.backoffS;
        for (int attempt = 0; attempt < std::max(1, mOptions.attempts); ++attempt) {
            if (attempt > 0) {
                std::this_thread::sleep_for(std::chrono::duration<double>(wait));
                wait = std::min(2.0, wait * 2.0);
            }
            auto got = once(curl, offset, length);
            if (got) {
                remember(offset, length, *got);
                return got;
            }
            last = got.error();
        }
        last.message = "after " + std::to_string(std::max(1, mOptions.attempts)) +
                       " attempts: " + last.message;
        return tl::unexpected(last);
    }

    Bytes once(CURL *curl, std::uint64_t offset, std::uint64_t length) {
        std::vector<std::uint8_t> body;
        body.reserve(std::size_t(length));
        Reply reply;
        const std::string range =
            std::to_string(offset) + "-" + std::to_string(offset + length - 1);
        curl_easy_reset(curl);
        curl_easy_setopt(curl, CURLOPT_URL, mUrl.c_str());
        curl_easy_setopt(curl, CURLOPT_RANGE, range.c_str());
        curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, onBody);
        curl_easy_setopt(curl, CURLOPT_WRITEDATA, &body);
        curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, onHeader);
        curl_easy_setopt(curl, CURLOPT_HEADERDATA, &reply);
        curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
        const long ms = long(std::ceil(mOptions.attemptTimeoutS * 1000.0));
        curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, ms);
        curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, std::min(ms, 3000L));
        curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 1L);
        curl_easy_setopt(curl, CURLOPT_MAXREDIRS, 3L);
        curl_easy_setopt(curl, CURLOPT_USERAGENT, "loamap-tools");
        const CURLcode rc = curl_easy_perform(curl);
        if (rc != CURLE_OK)
            return fail(ErrorCode::Io,
                        "bytes " + range + ": " + curl_easy_strerror(rc) +
                            (rc == CURLE_WRITE_ERROR ? " (more bytes than asked for)" : ""),
                        mUrl);
        curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &reply.status);
        if (reply.status != 206)
            return fail(ErrorCode::Io,
                        "bytes " + range + ": HTTP " + std::to_string(reply.status) +
                            (reply.status == 200 ? " (the server ignored the range)" : ""),
                        mUrl);
        if (!rangeIs(reply.contentRange, offset, length))
            return fail(ErrorCode::Io, "bytes " + range + ": the answer is another range", mUrl);
        if (body.size() != length)
            return fail(ErrorCode::Io,
                        "bytes " + range + ": " + std::to_string(body.size()) + " bytes came",
                        mUrl);
        return body;
    }

    void remember(std::uint64_t offset, std::uint64_t length,
                  const std::vector<std::uint8_t> &bytes) {
        if (mOptions.cacheDir.empty()) return;
        if (offset == 0 && length >= 64) { // the header: the cache generation of this pack
            std::string g = std::to_string(std::hash<std::string>{}(mUrl)) + "-" +
                            std::to_string(std::hash<std::string>{}(
                                std::string(bytes.begin(), bytes.begin() + 64)));
            std::lock_guard lock(mMutex);
            mGeneration = std::move(g);
            return; // the header itself is always read anew
        }
        const std::string f = cacheFile(offset, length);
        if (f.empty()) return;
        std::error_code ec;
        fs::create_directories(fs::path(f).parent_path(), ec);
        (void)writeFileAtomically(f, bytes); // a cache: a failed write only costs a refetch
    }

    std::string mUrl;
    HttpOptions mOptions;
    mutable std::mutex mMutex;
    std::condition_variable mWake;
    std::deque<Request> mQueue;
    std::string mGeneration;
    bool mStop = false;
    std::vector<std::thread> mThreads;
};

} // namespace

HttpOptions HttpOptions::fromEnvironment() {
    HttpOptions o;
    if (const char *a = std::getenv("LOAMAP_HTTP_ATTEMPTS"); a && *a)
        o.attempts = std::clamp(std::atoi(a), 1, 100);
    if (const char *t = std::getenv("LOAMAP_HTTP_TIMEOUT_S"); t && *t)
        o.attemptTimeoutS = std::clamp(std::atof(t), 0.1, 600.0);
    const char *c = std::getenv("LOAMAP_HTTP_CACHE");
    if (c && std::string(c) == "off") {
        o.cacheDir.clear();
    } else if (c && *c) {
        o.cacheDir = c;
    } else if (const char *x = std::getenv("XDG_CACHE_HOME"); x && *x) {
        o.cacheDir = std::string(x) + "/loamap";
    } else if (const char *h = std::getenv("HOME"); h && *h) {
        o.cacheDir = std::string(h) + "/.cache/loamap";
    }
    return o;
}

bool isUrl(const std::string &s) {
    return s.rfind("http://", 0) == 0 || s.rfind("https://", 0) == 0;
}

std::shared_ptr<pack::ByteSource> httpSource(const std::string &url, const HttpOptions &options) {
    return std::make_shared<HttpSource>(url, options);
}

Result<std::shared_ptr<const pack::PackReader>> openPack(const std::string &pathOrUrl) {
    if (!isUrl(pathOrUrl)) {
        auto r = pack::PackReader::open(pathOrUrl);
        if (!r) return tl::unexpected(r.error());
        return std::make_shared<const pack::PackReader>(std::move(*r));
    }
    const HttpOptions o = HttpOptions::fromEnvironment();
    // Each read is bounded by the source (attempts x timeout + backoff); the wait here too.
    const double bound = o.attempts * (o.attemptTimeoutS + 2.0) + 1.0;
    auto r = pack::PackReader::openSource(httpSource(pathOrUrl, o), bound);
    if (!r) return tl::unexpected(r.error());
    return std::make_shared<const pack::PackReader>(std::move(*r));
}

} // namespace loamap::tools
