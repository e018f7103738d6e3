// SPDX-License-Identifier: MIT
// A small command-line parser for the executables (the tools and loamap-pack): `--name value`,
// `--flag`, positionals; and how they report an error. In the tree only (not installed).
#pragma once

#include <loamap/Result.h>

#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace loamap::tools {

class Args {
  public:
    /**
     * Parses argv. `valued` names options that take a value (without "--"), `flags` those
     * that take none. Unknown options and missing values are InvalidArgument errors.
     */
    static Result<Args> parse(int argc, char **argv, const std::set<std::string> &valued,
                              const std::set<std::string> &flags);

    bool has(const std::string &name) const { return mValues.count(name) > 0; }
    std::optional<std::string> get(const std::string &name) const;
    Result<double> number(const std::string &name, double fallback) const;
    Result<int> integer(const std::string &name, int fallback) const;
    /** "X,Y" or "X,Y,Z" as doubles; `count` values exactly. */
    Result<std::vector<double>> numbers(const std::string &name, std::size_t count) const;
    const std::vector<std::string> &positionals() const { return mPositionals; }

  private:
    std::map<std::string, std::string> mValues;
    std::vector<std::string> mPositionals;
};

/** Runs `run(argc, argv)`; prints "<name>: error: <file>: <message>" and returns 1 on error,
 *  else the exit code `run` returned: the one place the executables print errors and set their
 *  exit code (STYLE.md section 4). */
template <typename F> int runTool(const char *name, F &&run, int argc, char **argv) {
    Result<int> r = run(argc, argv);
    if (!r) {
        std::fprintf(stderr, "%s: error: %s\n", name, r.error().describe().c_str());
        return 1;
    }
    return *r;
}

} // namespace loamap::tools
