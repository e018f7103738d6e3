// SPDX-License-Identifier: MIT
// The shown position between GPS fixes (loamap/Navigation.h): dead reckoning from the last fix
// by its speed and heading, and the correction towards each new fix eased at a bounded speed.
#pragma once

#include <loamap/Navigation.h>

#include <optional>

namespace loamap {

class LocationTrack {
  public:
    /** A fix at `positionM` (local metres of `fix`'s latitude and longitude). */
    void fix(glm::dvec2 positionM, const Location &fix);
    void clear() { mLast.reset(); }
    /** Where the user is shown at `timeS` (the app's clock). */
    ShownLocation at(double timeS) const;

  private:
    struct Fix {
        glm::dvec2 positionM{0.0};
        double headingDeg = 0.0; ///< NaN: unknown
        double speedMps = 0.0, accuracyM = 0.0, timeS = 0.0;
    };
    glm::dvec2 predicted(const Fix &f, double timeS) const;
    std::optional<Fix> mLast;
    glm::dvec2 mOffsetM{0.0}; ///< shown minus predicted at the last fix, eased out
};

} // namespace loamap
