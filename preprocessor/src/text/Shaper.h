// SPDX-License-Identifier: MIT
// Label text, shaped offline: UTF-8 cleaned (control characters dropped, cut at
// kMaxLabelCodepoints), put in visual order (FriBidi: right-to-left runs reversed, Arabic
// joined), shaped (HarfBuzz) with a primary font and, for characters it lacks, a fallback;
// each glyph used is rasterized once as a signed distance field (FreeType's SDF renderer) into
// one atlas. The runtime needs none of these libraries: it reads the pack's glyph runs.
#pragma once

#include <loamap/Result.h>
#include <loamap/pack/Manifest.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace loamap::prep {

class Split;

inline constexpr std::size_t kMaxLabelCodepoints = 64;

struct ShapeStats {
    std::size_t strings = 0;
    std::size_t cut = 0;     ///< longer than kMaxLabelCodepoints
    std::size_t cleaned = 0; ///< control characters or invalid UTF-8 removed
    std::size_t fallbackGlyphs = 0;
    std::size_t missingGlyphs = 0; ///< in neither font: left out
};

struct ShapedText {
    std::string text; ///< the cleaned UTF-8
    std::vector<pack::LabelGlyph> glyphs;
    float advancePx = 0.0f;
};

class Shaper {
  public:
    /** Opens the fonts (fallback may be empty); errors name the font file. */
    static Result<Shaper> open(const std::string &primaryFont, const std::string &fallbackFont,
                               float emPx = 24.0f, float spreadPx = 5.0f);
    ~Shaper();
    Shaper(Shaper &&) noexcept;
    Shaper &operator=(Shaper &&) noexcept;

    ShapedText shape(std::string_view utf8);
    /** Adds the font icons come from (e.g. Font Awesome); errors name the file. */
    Result<void> addIconFont(const std::string &path);
    /** One character as one glyph, unshaped: of the icon font (`icon`) or the primary font.
     *  Empty when the font lacks it. */
    ShapedText shapeGlyph(std::uint32_t codepoint, bool icon);
    /** Whether the primary font's glyph of `codepoint` is already in the atlas (costs nothing
     *  more to reference). */
    bool inAtlas(std::uint32_t codepoint) const;
    /** The atlas of every glyph shaped so far, each rasterized now (the work shared out over
     *  `split` and `threads`: every rank gets the same atlas) and packed. */
    pack::GlyphAtlas atlas(const Split &split, int threads) const;
    pack::GlyphAtlas atlas() const; ///< in one thread
    /** The glyphs shaped so far, (font, glyph id) in atlas order; and the same set as if this
     *  shaper had shaped them (on a rank that rasterizes a share of another's atlas). */
    std::vector<std::pair<int, unsigned>> glyphList() const;
    void useGlyphs(const std::vector<std::pair<int, unsigned>> &glyphs);

    const ShapeStats &stats() const noexcept;

  private:
    struct Impl;
    explicit Shaper(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> mImpl;
};

/** The fonts installed by tools/install-deps.sh: DejaVu Sans Bold, then GNU FreeSans; icons
 *  from Font Awesome 4 (fonts-font-awesome, SIL OFL 1.1). */
std::string defaultLabelFont();
std::string defaultFallbackFont();
std::string defaultIconFont();

} // namespace loamap::prep
