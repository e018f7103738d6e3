// SPDX-License-Identifier: MIT
#pragma once

namespace loamap::bench {

/** loamap-bench --iso-table [FRAMES]: the thesis' Table 5.2 (stepped terrain frame rate by grid
 *  size and step count) on the bundled SRTM tile N41E001 (Montserrat): terrain-only packs of
 *  64², 128² and 256² samples over the same 22 km box, stepped with 5, 10, 15 and 20 levels, at
 *  1024 x 768 over an orbit; prints the fps table (the thesis' GeForce 9800 GT figure beside it)
 *  and one JSON line per cell. Reports, never asserts. */
int runIsoTableBench(int frames);

} // namespace loamap::bench
