// throwkit::walking -- foot timelines and contact phases from a sequence of swings (internal header).
#pragma once

#include <throwkit/walking/footstep.hpp>
#include <throwkit/walking/pattern.hpp>
#include <throwkit/walking/reference.hpp>

#include <vector>

namespace throwkit::walking::detail
{

/// Foot timelines and contact phases for footholds.steps[j] swinging on [swingBegin[j], swingBegin[j] +
/// singleSupport] (single support on the other foot meanwhile); double support everywhere else on [0, duration].
void buildTimelines(const FootstepPlan& footholds, const std::vector<double>& swingBegin, double singleSupport,
                    double duration, double stepHeight, std::vector<FootInterval>& left,
                    std::vector<FootInterval>& right, std::vector<PhaseInterval>& phases);

}  // namespace throwkit::walking::detail
