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
    /// Pairs never disabled by sampling (a throw can really hit them): link names, either order.
    std::vector<std::pair<std::string, std::string>> keep;
    /// Called about every 1% of the samples with (done, total); may be empty.
    std::function<void(int, int)> progress;
};

/// One robot link pair and what sampling found.
struct AcmPair
{
    std::string a, b;      ///< link names (a before b in the model's link order)
    std::string reason;    ///< "Adjacent", "Always", "Never", or empty (stays enabled)
    int collisions = 0;    ///< samples in which the pair collided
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

/// Sample the matrix: adjacent pairs (parent-child, through links without geometry) are disabled outright;
/// every other pair of links with geometry is checked (plain self-collision, no SRDF, no ground, no padding)
/// on `samples` random configurations; > alwaysFraction -> "Always", 0 -> "Never", otherwise it stays
/// enabled. Pairs colliding at home are reported (atHome) but not disabled for that reason alone.
/// \throws InputError for a keep pair naming an unknown link, or what CollisionModel throws.
AcmResult generateAcm(const robots::Model& model, const AcmOptions& options = {});

/// SRDF text with every `disable_collisions` element of `srdfText` replaced by `pairs` (reason attributes
/// kept). Empty `srdfText`: a minimal `<robot name="robotName">` document.
std::string srdfWithDisabledPairs(const std::string& srdfText, const std::string& robotName,
                                  const std::vector<AcmPair>& pairs, const std::string& header = "");

}  // namespace throwkit::collision
