#pragma once
// Rules P2-P4 of the validator (docs/validation.md): where a removal sets its object down,
// against how the object stood, the table and the scene's place regions.

#include <array>
#include <string>
#include <vector>

#include "duet/core/shape.hpp"
#include "duet/core/types.hpp"
#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"
#include "duet/validate/validator.hpp"

namespace duet::validate::detail {

/// The lowest z of `shape` at `pose`.
double lowestPoint(const Shape& shape, const Pose& pose);

/// The x/y extent of `shape` at `pose`: {x_min, x_max, y_min, y_max}.
std::array<double, 4> footprint(const Shape& shape, const Pose& pose);

/// Empty when `place` (world <- object) keeps the object as it stood at `stood` but for a turn
/// about the world z (P2), rests on the table top or at the height it stood at (P3), and its
/// footprint lies inside the table and one of `regions` (the table when empty) (P4); otherwise
/// the first of these it breaks, as a phrase for the violation ("tilted 0.200 rad from how it
/// stood (P2)").
std::string placeProblem(const Shape& shape, const Pose& stood, const Pose& place,
                         const robot::Table& table, const std::vector<scene::PlaceRegion>& regions,
                         const ValidationSettings& settings);

}  // namespace duet::validate::detail
