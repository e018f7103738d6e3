// SPDX-License-Identifier: MIT
#include "Shaper.h"

#include "split/Split.h"

#include <loamap/pack/Format.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_MODULE_H
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fribidi.h>
#include <hb-ft.h>
#include <hb.h>
#include <map>
#include <mutex>
#include <stdexcept>

namespace loamap::prep {

namespace {

struct Bitmap {
    int width = 0, height = 0, left = 0, top = 0;
    std::vector<std::uint8_t> pixels;
};
void write(wire::Writer &w, const Bitmap &b) {
    w.pod(b.width), w.pod(b.height), w.pod(b.left), w.pod(b.top);
    w.pods(b.pixels);
}
bool read(wire::Reader &r, Bitmap &b) {
    return r.pod(b.width) && r.pod(b.height) && r.pod(b.left) && r.pod(b.top) && r.pods(b.pixels) &&
           b.width >= 0 && b.height >= 0 &&
           b.pixels.size() == std::size_t(b.width) * std::size_t(b.height);
}

// One FreeType library with the label fonts at their size. A library and its faces serve one
// thread at a time, so each thread that rasterizes takes a set of its own.
struct FontSet {
    FT_Library library = nullptr;
    FT_Face faces[3] = {nullptr, nullptr, nullptr}; ///< primary, fallback, icons
    FontSet() = default;
    FontSet(const FontSet &) = delete;
    FontSet &operator=(const FontSet &) = delete;
    ~FontSet() {
        for (FT_Face f : faces)
            if (f) FT_Done_Face(f);
        if (library) FT_Done_FreeType(library);
    }
    // Empty where a font was given but does not open (Shaper::open reports why).
    bool open(const std::string (&paths)[3], float emPx, float spreadPx) {
        if (!library && FT_Init_FreeType(&library) != 0) return false;
        FT_Int spread = FT_Int(spreadPx);
        FT_Property_Set(library, "sdf", "spread", &spread);
        for (int f = 0; f < 3; ++f) {
            if (faces[f]) continue;
            if (paths[f].empty()) continue;
            if (FT_New_Face(library, paths[f].c_str(), 0, &faces[f]) != 0) return false;
            FT_Set_Pixel_Sizes(faces[f], 0, FT_UInt(std::lround(emPx)));
        }
        return true;
    }
};

// Glyph `id` of `face` as a signed distance field (FreeType's SDF renderer); a space or a
// glyph that does not render is an empty bitmap.
Bitmap rasterize(FT_Face face, unsigned id) {
    Bitmap b;
    if (FT_Load_Glyph(face, id, FT_LOAD_DEFAULT) == 0 &&
        FT_Render_Glyph(face->glyph, FT_RENDER_MODE_SDF) == 0) {
        const FT_Bitmap &bm = face->glyph->bitmap;
        b.width = int(bm.width), b.height = int(bm.rows);
        b.left = face->glyph->bitmap_left, b.top = face->glyph->bitmap_top;
        b.pixels.resize(std::size_t(b.width) * std::size_t(b.height));
        for (int y = 0; y < b.height; ++y)
            for (int x = 0; x < b.width; ++x)
                b.pixels[std::size_t(y * b.width + x)] = // at the pack's six bits (GLYP)
                    pack::atlasValue(pack::atlasLevel(bm.buffer[std::ptrdiff_t(y) * bm.pitch + x]));
    }
    return b;
}

// UTF-8 to code points; invalid sequences and control characters are dropped (`cleaned`).
std::vector<std::uint32_t> decode(std::string_view s, bool &cleaned) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto b = std::uint8_t(s[i]);
        int n = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
        std::uint32_t cp = n == 1 ? b : n == 2 ? b & 0x1F : n == 3 ? b & 0x0F : b & 0x07;
        bool ok = n > 0 && i + std::size_t(n) <= s.size();
        for (int k = 1; ok && k < n; ++k) {
            const auto c = std::uint8_t(s[i + std::size_t(k)]);
            ok = (c >> 6) == 2;
            cp = (cp << 6) | (c & 0x3F);
        }
        ok = ok && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
        i += ok ? std::size_t(n) : 1;
        const bool control = cp < 0x20 || (cp >= 0x7F && cp < 0xA0) || cp == 0x2028 || cp == 0x2029;
        if (!ok || control) {
            cleaned = true;
            if (ok && (cp == '\t' || cp == '\n' || cp == '\r')) out.push_back(' ');
            continue;
        }
        out.push_back(cp);
    }
    // Collapse spaces, trim.
    std::vector<std::uint32_t> t;
    for (std::uint32_t c : out)
        if (!(c == ' ' && (t.empty() || t.back() == ' '))) t.push_back(c);
    while (!t.empty() && t.back() == ' ')
        t.pop_back();
    return t;
}

std::string encode(const std::vector<std::uint32_t> &cps) {
    std::string s;
    for (std::uint32_t c : cps) {
        if (c < 0x80) {
            s += char(c);
        } else if (c < 0x800) {
            s += char(0xC0 | (c >> 6)), s += char(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            s += char(0xE0 | (c >> 12)), s += char(0x80 | ((c >> 6) & 0x3F)),
                s += char(0x80 | (c & 0x3F));
        } else {
            s += char(0xF0 | (c >> 18)), s += char(0x80 | ((c >> 12) & 0x3F)),
                s += char(0x80 | ((c >> 6) & 0x3F)), s += char(0x80 | (c & 0x3F));
        }
    }
    return s;
}

} // namespace

struct Shaper::Impl {
    FontSet fontSet; ///< the faces HarfBuzz shapes with
    hb_font_t *fonts[2] = {nullptr, nullptr};
    std::string paths[3];
    float emPx = 24.0f, spreadPx = 5.0f;
    std::map<std::pair<int, unsigned>, std::uint16_t> glyphIndex; // (font, glyph) -> atlas
    std::vector<std::pair<int, unsigned>> glyphs; ///< in atlas order, rasterized by atlas()
    ShapeStats stats;

    ~Impl() {
        for (hb_font_t *f : fonts)
            if (f) hb_font_destroy(f);
    }

    std::uint16_t glyph(int font, unsigned id) {
        auto [it, added] = glyphIndex.try_emplace({font, id}, std::uint16_t(glyphs.size()));
        if (added) glyphs.emplace_back(font, id);
        return it->second;
    }
};

Shaper::Shaper(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}
Shaper::~Shaper() = default;
Shaper::Shaper(Shaper &&) noexcept = default;
Shaper &Shaper::operator=(Shaper &&) noexcept = default;

std::string defaultLabelFont() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"; }
std::string defaultFallbackFont() { return "/usr/share/fonts/truetype/freefont/FreeSans.ttf"; }
std::string defaultIconFont() {
    return "/usr/share/fonts/truetype/font-awesome/fontawesome-webfont.ttf";
}

Result<Shaper> Shaper::open(const std::string &primary, const std::string &fallback, float emPx,
                            float spreadPx) {
    auto impl = std::make_unique<Impl>();
    impl->emPx = emPx, impl->spreadPx = spreadPx;
    impl->paths[0] = primary, impl->paths[1] = fallback;
    for (const std::string &path : impl->paths)
        if (!path.empty() && !std::filesystem::exists(path))
            return fail(ErrorCode::Io,
                        "font not found (install fonts-dejavu-core and "
                        "fonts-freefont-ttf, or pass --font)",
                        path);
    if (!impl->fontSet.open(impl->paths, emPx, spreadPx)) {
        if (!impl->fontSet.library)
            return fail(ErrorCode::Environment, "cannot initialise FreeType");
        const int bad = impl->fontSet.faces[0] || impl->paths[0].empty() ? 1 : 0;
        return fail(ErrorCode::BadFormat, "cannot read as a font", impl->paths[bad]);
    }
    for (int f = 0; f < 2; ++f)
        if (impl->fontSet.faces[f])
            impl->fonts[f] = hb_ft_font_create_referenced(impl->fontSet.faces[f]);
    return Shaper(std::move(impl));
}

Result<void> Shaper::addIconFont(const std::string &path) {
    Impl &d = *mImpl;
    if (!std::filesystem::exists(path))
        return fail(ErrorCode::Io,
                    "icon font not found (install fonts-font-awesome, or pass "
                    "--icon-font)",
                    path);
    d.paths[2] = path;
    if (!d.fontSet.open(d.paths, d.emPx, d.spreadPx) || !d.fontSet.faces[2]) {
        d.paths[2].clear();
        return fail(ErrorCode::BadFormat, "cannot read as a font", path);
    }
    return {};
}

bool Shaper::inAtlas(std::uint32_t codepoint) const {
    const Impl &d = *mImpl;
    FT_Face face = d.fontSet.faces[0];
    const FT_UInt id = face ? FT_Get_Char_Index(face, codepoint) : 0;
    return id != 0 && d.glyphIndex.count({0, id}) > 0;
}

ShapedText Shaper::shapeGlyph(std::uint32_t codepoint, bool icon) {
    Impl &d = *mImpl;
    ShapedText out;
    const int font = icon ? 2 : 0;
    FT_Face face = d.fontSet.faces[font];
    const FT_UInt id = face ? FT_Get_Char_Index(face, codepoint) : 0;
    if (id == 0 || FT_Load_Glyph(face, id, FT_LOAD_DEFAULT) != 0) return out;
    out.text = encode({codepoint});
    out.glyphs.push_back({d.glyph(font, id), 0.0f, 0.0f});
    out.advancePx = float(face->glyph->advance.x / 64.0);
    return out;
}

ShapedText Shaper::shape(std::string_view utf8) {
    Impl &d = *mImpl;
    ShapedText out;
    d.stats.strings++;
    bool cleaned = false;
    std::vector<std::uint32_t> cps = decode(utf8, cleaned);
    d.stats.cleaned += cleaned ? 1 : 0;
    if (cps.size() > kMaxLabelCodepoints) {
        cps.resize(kMaxLabelCodepoints);
        while (!cps.empty() && cps.back() == ' ')
            cps.pop_back();
        d.stats.cut++;
    }
    out.text = encode(cps);
    if (cps.empty()) return out;
    // Visual order (right-to-left runs reversed, Arabic joined into presentation forms).
    std::vector<FriBidiChar> logical(cps.begin(), cps.end()), visual(cps.size() + 1, 0);
    FriBidiParType base = FRIBIDI_PAR_ON;
    if (!fribidi_log2vis(logical.data(), FriBidiStrIndex(logical.size()), &base, visual.data(),
                         nullptr, nullptr, nullptr))
        visual.assign(logical.begin(), logical.end());
    visual.resize(cps.size());
    // Runs of one font: the primary where it has the character, else the fallback.
    auto fontOf = [&](std::uint32_t cp) {
        for (int f = 0; f < 2; ++f)
            if (d.fontSet.faces[f] && FT_Get_Char_Index(d.fontSet.faces[f], cp) != 0) return f;
        return -1;
    };
    double pen = 0.0;
    std::size_t i = 0;
    while (i < visual.size()) {
        const int font = fontOf(visual[i]);
        std::size_t j = i + 1;
        while (j < visual.size() && fontOf(visual[j]) == font)
            ++j;
        if (font < 0) { // in neither font: left out
            d.stats.missingGlyphs += j - i;
            i = j;
            continue;
        }
        if (font == 1) d.stats.fallbackGlyphs += j - i;
        hb_buffer_t *buf = hb_buffer_create();
        hb_buffer_add_utf32(buf, visual.data() + i, int(j - i), 0, int(j - i));
        hb_buffer_guess_segment_properties(buf);
        hb_buffer_set_direction(buf, HB_DIRECTION_LTR); // already in visual order
        hb_shape(d.fonts[font], buf, nullptr, 0);
        unsigned n = 0;
        const hb_glyph_info_t *info = hb_buffer_get_glyph_infos(buf, &n);
        const hb_glyph_position_t *pos = hb_buffer_get_glyph_positions(buf, &n);
        for (unsigned k = 0; k < n && out.glyphs.size() < pack::kMaxLabelGlyphs; ++k) {
            pack::LabelGlyph g;
            g.glyph = d.glyph(font, info[k].codepoint);
            g.xPx = float(pen + pos[k].x_offset / 64.0);
            g.yPx = float(pos[k].y_offset / 64.0);
            out.glyphs.push_back(g);
            pen += pos[k].x_advance / 64.0;
        }
        hb_buffer_destroy(buf);
        i = j;
    }
    out.advancePx = float(pen);
    return out;
}

pack::GlyphAtlas Shaper::atlas(const Split &split, int threads) const {
    const Impl &d = *mImpl;
    pack::GlyphAtlas a;
    a.emPx = d.emPx, a.spreadPx = d.spreadPx;
    if (d.glyphs.empty()) return a;
    // The SDF renderer is nearly all of the labels' time (a few ms a glyph), and each glyph
    // is independent: shared out, every thread with fonts of its own (the shaping faces
    // serve the first).
    std::mutex poolMutex;
    std::vector<std::unique_ptr<FontSet>> pool;
    bool shapingFacesTaken = false;
    const std::vector<Bitmap> bitmaps = mapShared<Bitmap>(
        split, std::vector<double>(d.glyphs.size(), 1.0), threads, [&](std::size_t i) {
            const auto [font, id] = d.glyphs[i];
            std::unique_ptr<FontSet> own;
            {
                std::lock_guard<std::mutex> lock(poolMutex);
                if (!shapingFacesTaken) {
                    shapingFacesTaken = true;
                } else if (!pool.empty()) {
                    own = std::move(pool.back());
                    pool.pop_back();
                } else {
                    own = std::make_unique<FontSet>();
                    if (!own->open(d.paths, d.emPx, d.spreadPx)) // they opened for the shaping
                        throw std::runtime_error("cannot open the label fonts again (" +
                                                 d.paths[0] + ", " + d.paths[1] + ", " +
                                                 d.paths[2] + ")");
                }
            }
            const FontSet &set = own ? *own : d.fontSet;
            Bitmap b;
            if (set.faces[font]) b = rasterize(set.faces[font], id);
            std::lock_guard<std::mutex> lock(poolMutex);
            if (own)
                pool.push_back(std::move(own));
            else
                shapingFacesTaken = false;
            return b;
        });
    // Shelves, tallest glyphs first, in a 1024-wide atlas.
    constexpr int kWidth = 1024, kPad = 1;
    std::vector<std::size_t> order(bitmaps.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        return bitmaps[x].height > bitmaps[y].height;
    });
    a.glyphs.resize(bitmaps.size());
    int x = 0, y = 0, shelf = 0;
    for (std::size_t i : order) {
        const Bitmap &b = bitmaps[i];
        if (x + b.width + kPad > kWidth) x = 0, y += shelf + kPad, shelf = 0;
        a.glyphs[i] = {std::uint16_t(x),        std::uint16_t(y),     std::uint16_t(b.width),
                       std::uint16_t(b.height), std::int16_t(b.left), std::int16_t(b.top)};
        x += b.width + kPad;
        shelf = std::max(shelf, b.height);
    }
    a.width = kWidth;
    a.height = std::uint32_t(std::max(4, (y + shelf + 3) / 4 * 4));
    a.pixels.assign(std::size_t(a.width) * a.height, 0);
    for (std::size_t i = 0; i < bitmaps.size(); ++i) {
        const Bitmap &b = bitmaps[i];
        for (int r = 0; r < b.height; ++r)
            std::copy_n(b.pixels.data() + std::size_t(r) * std::size_t(b.width), b.width,
                        a.pixels.data() + std::size_t(a.glyphs[i].y + r) * a.width + a.glyphs[i].x);
    }
    return a;
}

pack::GlyphAtlas Shaper::atlas() const { return atlas(Split::local(), 1); }

const ShapeStats &Shaper::stats() const noexcept { return mImpl->stats; }

std::vector<std::pair<int, unsigned>> Shaper::glyphList() const { return mImpl->glyphs; }

void Shaper::useGlyphs(const std::vector<std::pair<int, unsigned>> &glyphs) {
    mImpl->glyphIndex.clear(), mImpl->glyphs.clear();
    for (const auto &[font, id] : glyphs)
        mImpl->glyph(font, id);
}

} // namespace loamap::prep
