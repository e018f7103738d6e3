// SPDX-License-Identifier: MIT
// One value of the options document, by the type of its field (render/OptionKeys.h): how it is
// read from JSON, written to it and described in docs/style.md.
#pragma once

#include "render/OptionKeys.h"

#include <nlohmann/json.hpp>
#include <string>

namespace loamap::keys {

/** Sets `field` from `j`: "" when `j` fits, else why not ("expected a colour ..., got 3":
 *  `field` may be partly set then, so documents are read onto a copy). */
std::string readValue(const nlohmann::json &j, Field field);
/** The value of `field` as JSON (floats as the shortest decimals that read back the same). */
nlohmann::ordered_json writeValue(Field field);
/** What the value is: "colour", "number or null", "alpha or vertical", ... */
std::string typeName(Field field);

} // namespace loamap::keys
