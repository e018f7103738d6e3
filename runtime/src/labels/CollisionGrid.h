// SPDX-License-Identifier: MIT
// The label placer's collision grid: occupied screen boxes by cell. Private to labels/.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace loamap::labels {

// Occupied boxes in a screen grid.
class CollisionGrid {
  public:
    CollisionGrid() = default;
    CollisionGrid(int width, int height, float cellPx) { reset(width, height, cellPx); }
    /** Empties the grid for a frame of this size, keeping the cells' memory (one grid serves
     *  every frame: no allocation once warm). */
    void reset(int width, int height, float cellPx) {
        mCell = std::max(cellPx, 4.0f);
        mW = int(std::ceil(float(width) / mCell)) + 1,
        mH = int(std::ceil(float(height) / mCell)) + 1;
        mCells.resize(std::size_t(mW) * std::size_t(mH));
        for (auto &c : mCells)
            c.clear();
    }
    bool free(const std::array<float, 4> &b) const {
        bool ok = true;
        visit(b, [&](const std::vector<std::array<float, 4>> &cell) {
            for (const auto &o : cell)
                ok = ok && (b[2] <= o[0] || b[0] >= o[2] || b[3] <= o[1] || b[1] >= o[3]);
        });
        return ok;
    }
    void insert(const std::array<float, 4> &b) {
        visit(b, [&](std::vector<std::array<float, 4>> &cell) { cell.push_back(b); });
    }

  private:
    template <typename Fn> void visit(const std::array<float, 4> &b, Fn &&fn) const {
        const_cast<CollisionGrid *>(this)->visitMut(b, fn);
    }
    template <typename Fn> void visitMut(const std::array<float, 4> &b, Fn &&fn) {
        const int x0 = std::clamp(int(b[0] / mCell), 0, mW - 1),
                  x1 = std::clamp(int(b[2] / mCell), 0, mW - 1);
        const int y0 = std::clamp(int(b[1] / mCell), 0, mH - 1),
                  y1 = std::clamp(int(b[3] / mCell), 0, mH - 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                fn(mCells[std::size_t(y) * mW + x]);
    }
    float mCell = 4.0f;
    int mW = 0, mH = 0;
    std::vector<std::vector<std::array<float, 4>>> mCells;
};

} // namespace loamap::labels
