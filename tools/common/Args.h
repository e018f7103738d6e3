// SPDX-License-Identifier: MIT
// A small command-line parser for the tools: `--name value`, `--flag`, positionals.
#pragma once

#include <loamap/Result.h>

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

} // namespace loamap::tools
