// SPDX-License-Identifier: MIT
// loamap_options.h: every key of the options document set through C and read back, partial
// documents, refusals that change nothing, style documents and the built-in styles.
#include "render/RenderHarness.h"

#include <loamap/StyleJson.h>
#include <loamap/loamap.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

using nlohmann::json;

namespace {

loamap_renderer *sampleRenderer(std::uint32_t *loaCount) {
    loamap_pack *pack = nullptr;
    if (loamap_pack_open(LOAMAP_SAMPLE_PACK, &pack) != LOAMAP_OK) {
        ADD_FAILURE() << loamap_last_error();
        return nullptr;
    }
    loamap_pack_info(pack, loaCount, nullptr, nullptr);
    loamap_renderer *r = nullptr;
    if (loamap_renderer_create(pack, &r) != LOAMAP_OK) ADD_FAILURE() << loamap_last_error();
    loamap_pack_destroy(pack);
    return r;
}

json optionsOf(const loamap_renderer *r) {
    size_t needed = 0;
    EXPECT_EQ(loamap_get_options_json(r, nullptr, 0, &needed), LOAMAP_OK); // the size only
    std::string buf(needed, '\0');
    EXPECT_EQ(loamap_get_options_json(r, buf.data(), buf.size(), &needed), LOAMAP_OK);
    return json::parse(buf.c_str());
}

json::json_pointer pointerOf(std::string_view key) {
    json::json_pointer p;
    for (std::size_t dot; (dot = key.find('.')) != std::string_view::npos;
         key.remove_prefix(dot + 1))
        p /= std::string(key.substr(0, dot));
    return p / std::string(key);
}

// {"a": {"b": value}} for key "a.b".
std::string documentOf(std::string_view key, const json &value) {
    json doc;
    doc[pointerOf(key)] = value;
    return doc.dump();
}

} // namespace

TEST(CApiOptionsGLTest, EveryKeySetThroughCReadsBack) {
    ASSERT_NE(loamap::test::sharedHeadless(64, 64), nullptr);
    std::uint32_t loas = 0;
    loamap_renderer *r = sampleRenderer(&loas);
    ASSERT_NE(r, nullptr);
    ASSERT_GE(loas, 2u); // the samples set the corridor to LOA 1
    const json defaults = optionsOf(r);
    EXPECT_EQ(defaults, json::parse(loamap::optionsJson(loamap::MapOptions{})));
    std::size_t set = 0;
    for (const loamap::OptionKey &k : loamap::optionKeys()) {
        SCOPED_TRACE(std::string(k.key));
        json value;
        if (k.key == "loa.range_overrides") { // one range per LOA of the pack
            for (std::uint32_t i = 0; i < loas; ++i)
                value.push_back(
                    {100.0 * i, 100.0 * i + 50.0, 100.0 * i + 150.0, 100.0 * i + 200.0});
        } else {
            ASSERT_FALSE(k.sample.empty()) << "no sample value";
            value = json::parse(k.sample);
        }
        const json before = optionsOf(r);
        char err[256] = "unchanged";
        ASSERT_EQ(loamap_set_options_json(r, documentOf(k.key, value).c_str(), err, sizeof err),
                  LOAMAP_OK)
            << loamap_last_error();
        EXPECT_STREQ(err, "");
        const json after = optionsOf(r);
        // What C++ makes of the same value (colours as components, floats as written).
        loamap::MapOptions o;
        ASSERT_TRUE(loamap::applyOptionsJson(documentOf(k.key, value), o));
        const json expected = json::parse(loamap::optionsJson(o)).at(pointerOf(k.key));
        EXPECT_EQ(after.at(pointerOf(k.key)), expected);
        EXPECT_NE(after.at(pointerOf(k.key)), defaults.at(pointerOf(k.key)));
        // A partial document changes only its key.
        json other = after, was = before;
        other[pointerOf(k.key)] = nullptr, was[pointerOf(k.key)] = nullptr;
        EXPECT_EQ(other, was);
        ++set;
    }
    EXPECT_EQ(set, loamap::optionKeys().size());
    loamap_renderer_destroy(r);
}

TEST(CApiOptionsGLTest, RefusalsNameTheKeyAndChangeNothing) {
    ASSERT_NE(loamap::test::sharedHeadless(64, 64), nullptr);
    std::uint32_t loas = 0;
    loamap_renderer *r = sampleRenderer(&loas);
    ASSERT_NE(r, nullptr);
    const json before = optionsOf(r);
    struct Case {
        const char *doc, *message;
    };
    for (const Case &c : {
             Case{R"({"style": {"kinds": {"water": 3}}})",
                  "'style.kinds.water': expected a colour"},
             Case{R"({"style": {"kinds": {"watr": "#ff0000"}}})", "unknown key 'watr'"},
             Case{R"({"labels": {"fill": [0, 0, 2]}})", "'labels.fill': colour component 2 is 2"},
             Case{R"({"view": {"mode": "fisheye"}})", "'view.mode': expected perspective"},
             Case{R"({"labels": {"size_px": 1000}})", "label options: size 4..128 px"},
             Case{R"({"route": {"corridor_loa": 99}})", "corridor LOA in the pack"},
             Case{R"({"landmarks": {"overrides": [{"landmark": 99999}]}})", "no landmark 99999"},
             Case{R"({"route": {"colour": "#000000"}, "loa": {"snap": "yes"}})",
                  "'loa.snap': expected true or false"},
             Case{"[1, 2]", "expected a JSON object"},
         }) {
        SCOPED_TRACE(c.doc);
        char err[512] = "";
        EXPECT_EQ(loamap_set_options_json(r, c.doc, err, sizeof err),
                  LOAMAP_ERROR_INVALID_ARGUMENT);
        EXPECT_NE(std::string(err).find(c.message), std::string::npos) << err;
        EXPECT_STREQ(err, loamap_last_error());
        EXPECT_EQ(optionsOf(r), before);
    }
    char small[8] = "xxxxxxx"; // the message is cut to fit
    EXPECT_NE(loamap_set_options_json(r, "{\"x\": 1}", small, sizeof small), LOAMAP_OK);
    EXPECT_EQ(std::string(small), std::string(loamap_last_error()).substr(0, 7));
    EXPECT_EQ(loamap_set_options_json(r, nullptr, nullptr, 0), LOAMAP_ERROR_INVALID_ARGUMENT);
    char tiny[4];
    size_t needed = 0;
    EXPECT_EQ(loamap_get_options_json(r, tiny, sizeof tiny, &needed),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_GT(needed, 1000u);
    loamap_renderer_destroy(r);
}

TEST(CApiOptionsGLTest, StylesByDocumentAndByName) {
    ASSERT_NE(loamap::test::sharedHeadless(64, 64), nullptr);
    std::uint32_t loas = 0;
    loamap_renderer *r = sampleRenderer(&loas);
    ASSERT_NE(r, nullptr);
    ASSERT_EQ(loamap_set_options_json(r, R"({"loa": {"snap": true}})", nullptr, 0), LOAMAP_OK);
    ASSERT_EQ(loamap_set_style_json(r, "night", nullptr, 0), LOAMAP_OK) << loamap_last_error();
    loamap::MapOptions night;
    ASSERT_TRUE(loamap::applyStyleJson(*loamap::builtinStyle("night"), night));
    json o = optionsOf(r);
    EXPECT_EQ(o["style"], json::parse(loamap::optionsJson(night))["style"]);
    EXPECT_EQ(o["loa"]["snap"], true); // a style sets the look only
    ASSERT_EQ(
        loamap_set_style_json(r, R"( {"style": {"kinds": {"water": "#0000ff"}}})", nullptr, 0),
        LOAMAP_OK);
    EXPECT_EQ(optionsOf(r)["style"]["kinds"]["water"], json::parse("[0, 0, 1, 1]"));
    char err[256];
    EXPECT_EQ(loamap_set_style_json(r, R"({"loa": {"snap": false}})", err, sizeof err),
              LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(err).find("'loa' is not a style key"), std::string::npos) << err;
    EXPECT_EQ(loamap_set_style_json(r, "dusk", err, sizeof err), LOAMAP_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(err).find("'dusk'"), std::string::npos) << err;
    ASSERT_EQ(loamap_set_style_json(r, "day", nullptr, 0), LOAMAP_OK);
    EXPECT_EQ(optionsOf(r)["style"],
              json::parse(loamap::optionsJson(loamap::MapOptions{}))["style"]);
    loamap_renderer_destroy(r);
}
