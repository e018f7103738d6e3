// SPDX-License-Identifier: MIT
#include "text/Icons.h"

#include <array>

namespace loamap::prep {

IconCharacter iconOf(pack::PoiCategory c) {
    // Font Awesome 4.7 code points, by pack::PoiCategory (docs/map-content.md lists the names).
    static constexpr std::array<std::uint32_t, pack::kPoiCategoryCount> kIcons{
        0xF0F5, // restaurant: cutlery
        0xF0F5, // fast_food: cutlery
        0xF0F4, // cafe: coffee
        0xF0FC, // bar: beer
        0xF000, // nightlife: glass
        0xF07A, // supermarket: shopping-cart
        0xF290, // shop: shopping-bag
        0xF0FA, // pharmacy: medkit
        0xF0FD, // hospital: h-square
        0xF0F1, // doctor: stethoscope
        0xF0D6, // bank: money
        0xF09D, // atm: credit-card
        0xF0E0, // post_office: envelope
        0xF1B9, // fuel: car
        'P',    // parking: the label font's P
        0xF207, // bus_stop: bus
        0xF238, // tram_stop: train
        0xF238, // station: train
        0xF239, // subway: subway
        0xF1BA, // taxi: taxi
        0xF206, // bicycle: bicycle
        0xF21A, // ferry: ship
        0xF072, // airport: plane
        0xF236, // hotel: bed
        0xF19C, // museum: university (a columned front)
        0xF005, // attraction: star
        0xF1E5, // viewpoint: binoculars
        0xF05A, // information: info-circle
        0xF145, // theatre: ticket
        0xF02D, // library: book
        0xF19D, // school: graduation-cap
        0xF0F3, // place_of_worship: bell
        0xF1BB, // park: tree
        0xF1AE, // playground: child
        0xF1E3, // sports: futbol-o
        0xF183, // toilets: male
        0xF132, // police: shield
        0xF134, // fire_station: fire-extinguisher
        0xF0F7, // town_hall: building-o
        0xF024, // monument: flag
    };
    const auto i = std::size_t(c);
    if (i >= kIcons.size()) return {0xF041, true}; // map-marker
    return {kIcons[i], kIcons[i] >= 0xF000};
}

} // namespace loamap::prep
