// SPDX-License-Identifier: MIT
#include <loamap/Args.h>

#include <gtest/gtest.h>

using loamap::tools::Args;

namespace {
loamap::Result<Args> parse(std::vector<std::string> words) {
    std::vector<char *> argv;
    static std::string prog = "prog";
    argv.push_back(prog.data());
    for (auto &w : words)
        argv.push_back(w.data());
    return Args::parse(static_cast<int>(argv.size()), argv.data(), {"width", "look-at", "output"},
                       {"ids"});
}
} // namespace

TEST(ArgsTest, ParsesValuesFlagsAndPositionals) {
    auto a = parse({"scene", "--width", "640", "--look-at=1.5,-2", "-o", "x.png", "--ids"});
    ASSERT_TRUE(a) << a.error().message;
    EXPECT_EQ(*a->integer("width", 0), 640);
    EXPECT_EQ(*a->get("output"), "x.png");
    EXPECT_TRUE(a->has("ids"));
    auto xy = a->numbers("look-at", 2);
    ASSERT_TRUE(xy);
    EXPECT_DOUBLE_EQ((*xy)[1], -2.0);
    ASSERT_EQ(a->positionals().size(), 1u);
}

TEST(ArgsTest, RejectsBadInputWithMessages) {
    EXPECT_FALSE(parse({"--bogus"}));
    EXPECT_FALSE(parse({"--width"}));
    auto a = parse({"--width", "12x"});
    ASSERT_TRUE(a);
    auto w = a->integer("width", 0);
    ASSERT_FALSE(w);
    EXPECT_NE(w.error().message.find("--width"), std::string::npos);
    auto b = parse({"--look-at", "1"});
    ASSERT_TRUE(b);
    EXPECT_FALSE(b->numbers("look-at", 2));
}
