// SPDX-License-Identifier: MIT
// The options and style documents (loamap/StyleJson.h): every key of the table reads and writes
// back, bad documents are refused naming the key and leave the options as they were, and the
// built-in styles are what they say.
#include <loamap/StyleJson.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

using namespace loamap;
using nlohmann::json;

namespace {

std::vector<std::string> partsOf(std::string_view key) {
    std::vector<std::string> parts;
    for (std::size_t dot; (dot = key.find('.')) != std::string_view::npos;
         key.remove_prefix(dot + 1))
        parts.emplace_back(key.substr(0, dot));
    parts.emplace_back(key);
    return parts;
}

// The value of dotted `key` in a document.
json valueAt(const std::string &doc, std::string_view key) {
    json::json_pointer p;
    for (const std::string &part : partsOf(key))
        p /= part;
    return json::parse(doc).at(p);
}

// {"a": {"b": value}} for key "a.b".
std::string documentOf(std::string_view key, const std::string &valueJson) {
    json doc = json::parse(valueJson);
    const auto parts = partsOf(key);
    for (auto it = parts.rbegin(); it != parts.rend(); ++it)
        doc = json{{*it, doc}};
    return doc.dump();
}

} // namespace

TEST(StyleJsonTest, EveryKeyIsUniqueDocumentedAndItsSampleChangesOnlyIt) {
    std::set<std::string_view> seen;
    const std::string defaults = optionsJson(MapOptions{});
    for (const OptionKey &k : optionKeys()) {
        SCOPED_TRACE(std::string(k.key));
        EXPECT_TRUE(seen.insert(k.key).second) << "twice in the table";
        EXPECT_FALSE(k.doc.empty());
        EXPECT_FALSE(k.type.empty());
        EXPECT_TRUE(k.style || !k.key.starts_with("style.")) << "style.* keys are style keys";
        if (k.sample.empty()) continue; // depends on the pack (the C API test sets it)
        MapOptions o;
        ASSERT_TRUE(applyOptionsJson(documentOf(k.key, std::string(k.sample)), o));
        const std::string after = optionsJson(o);
        EXPECT_NE(valueAt(after, k.key), valueAt(defaults, k.key)) << "the sample is the default";
        std::string at = "/" + partsOf(k.key)[0];
        for (std::size_t i = 1; i < partsOf(k.key).size(); ++i)
            at += "/" + partsOf(k.key)[i];
        for (const json &change : json::diff(json::parse(defaults), json::parse(after)))
            EXPECT_TRUE(change["path"].get<std::string>().starts_with(at)) << change.dump();
    }
    EXPECT_GT(seen.size(), 90u);
}

TEST(StyleJsonTest, OptionsAndStylesRoundTrip) {
    MapOptions o;
    for (const OptionKey &k : optionKeys()) {
        if (k.sample.empty()) continue;
        ASSERT_TRUE(applyOptionsJson(documentOf(k.key, std::string(k.sample)), o)) << k.key;
    }
    o.loa.rangeOverrides = {{0.0f, 10.0f, 200.5f, 300.0f}, {200.0f, 300.0f, 3.4e38f, 3.4e38f}};
    o.style.kindColours[4] = glm::vec4(0.1f, 0.2f, 0.3f, 0.7f);
    const std::string doc = optionsJson(o);
    MapOptions back;
    ASSERT_TRUE(applyOptionsJson(doc, back));
    EXPECT_EQ(optionsJson(back), doc);
    EXPECT_EQ(back.style.kindColours[4], o.style.kindColours[4]); // floats exactly
    EXPECT_EQ(back.loa.rangeOverrides, o.loa.rangeOverrides);
    EXPECT_EQ(back.labels.fill, o.labels.fill);

    MapOptions styled;
    ASSERT_TRUE(applyStyleJson(styleJson(o), styled));
    EXPECT_EQ(styleJson(styled), styleJson(o));
    EXPECT_EQ(styled.loa.transition, MapOptions{}.loa.transition); // a style sets the look only
    EXPECT_EQ(styled.terrain.style, o.terrain.style);
}

TEST(StyleJsonTest, BadDocumentsAreRefusedNamingTheKeyAndChangeNothing) {
    MapOptions o;
    o.style.kindColours[4] = glm::vec4(0.5f);
    const std::string before = optionsJson(o);
    struct Case {
        const char *doc, *message;
    };
    for (const Case &c : {
             Case{R"({"style": {"kinds": {"water": 3}}})",
                  "'style.kinds.water': expected a colour"},
             Case{R"({"style": {"kinds": {"watr": "#ff0000"}}})",
                  "unknown key 'watr' in 'style.kinds' (did you mean 'water'?)"},
             Case{R"({"style": {"kinds": {"water": [1.5, 0, 0]}}})",
                  "'style.kinds.water': colour component 0 is 1.5, outside 0..1"},
             Case{R"({"style": {"kinds": {"water": "#12345"}}})", "'style.kinds.water': expected"},
             Case{R"({"style": {"height_low": "#11223344"}})", "'style.height_low': expected"},
             Case{R"({"style": {"ground": 1}})", "'style.ground': expected true or false"},
             Case{R"({"loa": {"snap": true}})", "'loa' is not a style key"},
             Case{R"({"labels": {"enabled": false}})", "'labels.enabled' is not a style key"},
             Case{R"({"terrain": {"style": "flat"}})",
                  "'terrain.style': expected shaded, hypsometric, tinted or tanaka"},
             Case{R"({"labels": {"fill": "#ffffff"}, "colour": 1})", "unknown key 'colour'"},
             Case{R"({"style": 3})", "'style': expected an object of keys"},
             Case{R"({"style": )", "not JSON"},
         }) {
        SCOPED_TRACE(c.doc);
        MapOptions edited = o;
        auto r = applyStyleJson(c.doc, edited);
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().message.find(c.message), std::string::npos) << r.error().message;
        EXPECT_EQ(optionsJson(edited), before);
    }
    // Keys a document names before the bad one are not applied either.
    MapOptions edited = o;
    ASSERT_FALSE(
        applyOptionsJson(R"({"route": {"colour": "#000000"}, "loa": {"snap": 2}})", edited));
    EXPECT_EQ(optionsJson(edited), before);
    // Integers are integers; a landmark override names its members.
    auto r = applyOptionsJson(R"({"landmarks": {"max_landmarks": 2.5}})", edited);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("'landmarks.max_landmarks': expected an integer"),
              std::string::npos);
    r = applyOptionsJson(R"({"landmarks": {"overrides": [{"landmark": 1, "wieght": 2}]}})", edited);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("entry 0: wieght: unknown key"), std::string::npos)
        << r.error().message;
}

TEST(StyleJsonTest, ColoursAreHexOrComponents) {
    MapOptions o;
    // A dotted key may also stand flat.
    ASSERT_TRUE(
        applyStyleJson(R"({"style.ground": false, "style": {"kinds.water": "#0000ff"}})", o));
    EXPECT_FALSE(o.style.ground);
    EXPECT_EQ(o.style.kindColours[4], glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    ASSERT_TRUE(applyStyleJson(R"({"style": {"kinds": {"water": "#ff000080", "green": "#00ff00",
        "wood": [0, 0, 1], "road": [0.5, 0.5, 0.5, 0.25]}}})",
                               o));
    EXPECT_EQ(o.style.kindColours[4], glm::vec4(1.0f, 0.0f, 0.0f, 128.0f / 255.0f));
    EXPECT_EQ(o.style.kindColours[5], glm::vec4(0.0f, 1.0f, 0.0f, 1.0f));
    EXPECT_EQ(o.style.kindColours[6], glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    EXPECT_EQ(o.style.kindColours[3], glm::vec4(0.5f, 0.5f, 0.5f, 0.25f));
}

TEST(StyleJsonTest, BuiltInStyles) {
    EXPECT_FALSE(builtinStyle("dusk"));
    auto day = builtinStyle("day");
    ASSERT_TRUE(day);
    EXPECT_EQ(*day, styleJson(MapOptions{}));
    auto night = builtinStyle("night");
    ASSERT_TRUE(night);
    MapOptions o;
    ASSERT_TRUE(applyStyleJson(*night, o));
    const MapStyle d;
    auto luma = [](glm::vec4 c) { return 0.3f * c.r + 0.59f * c.g + 0.11f * c.b; };
    for (std::size_t k : {0u, 1u, 3u, 4u, 8u}) // building, block, road, water, ground: darker
        EXPECT_LT(luma(o.style.kindColours[k]), 0.5f * luma(d.kindColours[k])) << k;
    EXPECT_GT(o.style.kindColours[4].b, o.style.kindColours[4].r); // the water stays blue
    EXPECT_GT(o.style.outlineShade, 1.0f);                         // light road outlines
    EXPECT_GT(luma(o.labels.fill), luma(o.labels.halo));           // light text, dark halo
    EXPECT_LT(luma(o.style.skyZenith), 0.1f);
    // Applying day after night gives the day back, whole.
    ASSERT_TRUE(applyStyleJson(*day, o));
    EXPECT_EQ(styleJson(o), *day);
}
