// SPDX-License-Identifier: MIT
// The icon of each POI category: a character of the icon font (Font Awesome 4, the Debian
// package fonts-font-awesome) or, where it has none that reads, of the label font.
#pragma once

#include <loamap/pack/Pois.h>

#include <cstdint>

namespace loamap::prep {

struct IconCharacter {
    std::uint32_t codepoint = 0;
    bool iconFont = true; ///< false: the label font's character (a bold "P" for parking)
};

IconCharacter iconOf(pack::PoiCategory category);

/** The notice the icon font's licence asks for, stored in the pack's attribution. */
inline constexpr char kIconFontNotice[] = "Icons: Font Awesome by Dave Gandy (SIL OFL 1.1)";

} // namespace loamap::prep
