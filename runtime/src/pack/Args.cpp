// SPDX-License-Identifier: MIT
#include <loamap/Args.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace loamap::tools {

Result<Args> Args::parse(int argc, char **argv, const std::set<std::string> &valued,
                         const std::set<std::string> &flags) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        std::string s = argv[i];
        if (s == "-o") s = "--output";
        if (s.rfind("--", 0) == 0 && s.size() > 2) {
            std::string name = s.substr(2);
            std::string value;
            if (auto eq = name.find('='); eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
                if (!valued.count(name))
                    return fail(ErrorCode::InvalidArgument, "option --" + name + " takes no value");
            } else if (valued.count(name)) {
                if (i + 1 >= argc)
                    return fail(ErrorCode::InvalidArgument, "option --" + name + " needs a value");
                value = argv[++i];
            } else if (!flags.count(name)) {
                return fail(ErrorCode::InvalidArgument, "unknown option --" + name);
            }
            a.mValues[name] = value;
        } else {
            a.mPositionals.push_back(s);
        }
    }
    return a;
}

std::optional<std::string> Args::get(const std::string &name) const {
    auto it = mValues.find(name);
    if (it == mValues.end()) return std::nullopt;
    return it->second;
}

namespace {

Result<double> parseDouble(const std::string &name, const std::string &text) {
    errno = 0;
    char *end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v))
        return fail(ErrorCode::InvalidArgument, "--" + name + ": '" + text + "' is not a number");
    return v;
}

} // namespace

Result<double> Args::number(const std::string &name, double fallback) const {
    auto v = get(name);
    if (!v) return fallback;
    return parseDouble(name, *v);
}

Result<int> Args::integer(const std::string &name, int fallback) const {
    auto v = number(name, fallback);
    if (!v) return tl::unexpected(v.error());
    if (*v != std::floor(*v) || std::fabs(*v) > 1e9)
        return fail(ErrorCode::InvalidArgument, "--" + name + " must be an integer");
    return static_cast<int>(*v);
}

Result<std::vector<double>> Args::numbers(const std::string &name, std::size_t count) const {
    auto v = get(name);
    if (!v) return fail(ErrorCode::InvalidArgument, "--" + name + " missing");
    std::vector<double> out;
    std::stringstream ss(*v);
    std::string part;
    while (std::getline(ss, part, ',')) {
        auto d = parseDouble(name, part);
        if (!d) return tl::unexpected(d.error());
        out.push_back(*d);
    }
    if (out.size() != count)
        return fail(ErrorCode::InvalidArgument,
                    "--" + name + " needs " + std::to_string(count) + " comma-separated numbers");
    return out;
}

} // namespace loamap::tools
