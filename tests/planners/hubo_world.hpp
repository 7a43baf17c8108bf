// The Hubo KHR-4 with its collision model and the shared right_arm_waist test map (built once into
// build/test-srm-cache by the srm_test_map fixture), for the planner tests.
#pragma once

#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/loader.hpp>
#include <throwkit/srm/cache.hpp>

#include <string>

namespace throwkit::test
{

struct HuboWorld
{
    robots::Model model = robots::loadModel(std::string(THROWKIT_SOURCE_DIR) + "/robots/hubo_khr4/hubo_khr4.urdf");
    collision::CollisionModel cm{model};
    srm::SparseReachableMap map;
    HuboWorld()
    {
        srm::BuildOptions o;
        o.group = "right_arm_waist";
        o.ee = "ball";
        o.samples = 1000000;
        map = srm::findOrBuild(model, o, std::string(THROWKIT_BINARY_DIR) + "/test-srm-cache");
    }
};

inline const HuboWorld& huboWorld()
{
    static const HuboWorld w;
    return w;
}

}  // namespace throwkit::test
