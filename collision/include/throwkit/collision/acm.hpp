// throwkit::collision -- allowed-collision-matrix generator (MoveIt setup assistant's sampling method) and the
// SRDF `disable_collisions` writer.
#pragma once

#include <throwkit/robots/model.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace throwkit::collision
{

struct AcmOptions
{
    int samples = 10000;          ///< random configurations, uniform within the joint limits
    std::uint64_t seed = 1;       ///< same seed, same model -> same matrix
    double alwaysFraction = 0.95; ///< a pair colliding in more than this fraction of samples is "Always"
    /// Pairs never disabled by sampling (a throw can really hit them): link names, either order; a name may be
    /// a shell-style pattern (`Body_RF*`, `Body_L[EW]*`), which keeps every matching pair of links with geometry
    /// that is not adjacent.
    std::vector<std::pair<std::string, std::string>> keep;
    /// Pairs disabled by hand review whatever sampling says (reason "User"), e.g. joint housings around one
    /// joint that the primitive shells make overlap. Plain link names.
    std::vector<std::pair<std::string, std::string>> disable;
    /// Extra sampling focused on the motions that matter (e.g. the throwing arm): each entry names SRDF groups
    /// joined by '+' ("right_arm_waist+right_leg"); `samples` more configurations move only those joints, the
    /// rest stay at home. A pair hit in any focused sample is not "Never". "Always" counts the uniform samples.
    std::vector<std::string> focus;
    /// Called about every 1% of the samples with (done, total); may be empty.
    std::function<void(int, int)> progress;
};

/// One robot link pair and what sampling found.
struct AcmPair
{
    std::string a, b;      ///< link names (a before b in the model's link order)
    std::string reason;    ///< "Adjacent", "Always", "Never", "User", or empty (stays enabled)
    int collisions = 0;    ///< uniform samples in which the pair collided
    int focusCollisions = 0;  ///< focused samples in which the pair collided
    bool atHome = false;   ///< the pair collides in the home configuration
    bool kept = false;     ///< in AcmOptions::keep (never disabled by sampling)
};

struct AcmResult
{
    int samples = 0;
    std::vector<AcmPair> pairs;     ///< every pair of links with geometry, in link order
    std::vector<AcmPair> disabled;  ///< the pairs with a reason, in link order
    double seconds = 0.0;
};

/// Sample the matrix (MoveIt setup assistant's method): adjacent pairs (parent-child, through links without
/// geometry) are disabled outright; every other pair of links with geometry is checked (self-collision, no
/// SRDF, no ground, no padding) on `samples` configurations uniform within the limits (and on the focused
/// samples); > alwaysFraction of the uniform samples -> "Always", never hit -> "Never", otherwise it stays
/// enabled. Pairs colliding at home are reported (atHome) but not disabled for that reason alone.
/// \throws InputError for a keep pair naming an unknown link, an unknown focus group, or what CollisionModel
/// throws.
AcmResult generateAcm(const robots::Model& model, const AcmOptions& options = {});

/// SRDF text with every `disable_collisions` element of `srdfText` replaced by `pairs` (reason attributes
/// kept). Empty `srdfText`: a minimal `<robot name="robotName">` document.
std::string srdfWithDisabledPairs(const std::string& srdfText, const std::string& robotName,
                                  const std::vector<AcmPair>& pairs, const std::string& header = "");

}  // namespace throwkit::collision
