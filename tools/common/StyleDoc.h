// SPDX-License-Identifier: MIT
// docs/style.md, made from the options' key table (loamap-render --style-doc).
#pragma once

#include <string>

namespace loamap::tools {

/** The page: the document format, every key with its type, default and meaning, the
 *  built-in styles. */
std::string styleMarkdown();

} // namespace loamap::tools
