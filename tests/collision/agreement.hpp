// Agreement of the fast path with plain FCL on random poses of a real model (shared by the Hubo and UR5 tests).
#pragma once

#include "collision_models.hpp"

#include <throwkit/collision/checker.hpp>
#include <throwkit/robots/kinematics.hpp>
#include <throwkit/robots/loader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

namespace throwkit::test
{

struct Agreement
{
    int poses = 0, colliding = 0, self = 0, ground = 0;
    long fastCalls = 0, plainCalls = 0;
};

/// Random whole-body poses: verdict and pair set of the fast path == plain FCL over every enabled pair.
inline Agreement agree(const collision::CollisionModel& cm, int n, unsigned seed)
{
    const robots::Model& model = cm.model();
    collision::CollisionData cd(cm);
    robots::Data kin(model);
    std::mt19937_64 rng(seed);
    std::vector<collision::BodyPair> fast, plain;
    Agreement a;
    for (int i = 0; i < n; ++i)
    {
        robots::forwardKinematics(model, kin, test::randomConfiguration(model, rng));
        collision::collidingPairs(cm, cd, kin, fast);
        a.fastCalls += cd.narrowPhaseCalls();
        collision::collidingPairsPlain(cm, cd, kin, plain);
        a.plainCalls += cd.narrowPhaseCalls();
        const auto v = collision::check(cm, cd, kin);
        const auto vp = collision::checkPlain(cm, cd, kin);
        EXPECT_EQ(fast, plain) << "pose " << i;
        EXPECT_EQ(v, vp) << "pose " << i;
        if (fast != plain || v != vp)
            break;
        ++a.poses;
        a.colliding += plain.empty() ? 0 : 1;
        a.self += v == collision::Verdict::SelfCollision ? 1 : 0;
        a.ground += v == collision::Verdict::GroundCollision ? 1 : 0;
    }
    return a;
}

/// Minimum distance of the fast path == FCL distance() over every enabled pair.
inline int agreeDistance(const collision::CollisionModel& cm, int n, unsigned seed)
{
    const robots::Model& model = cm.model();
    collision::CollisionData cd(cm);
    robots::Data kin(model);
    std::mt19937_64 rng(seed);
    int ok = 0;
    for (int i = 0; i < n; ++i)
    {
        robots::forwardKinematics(model, kin, test::randomConfiguration(model, rng));
        const auto fast = collision::minimumDistance(cm, cd, kin);
        const auto plain = collision::minimumDistancePlain(cm, cd, kin);
        EXPECT_EQ(fast.distance, plain.distance) << "pose " << i;
        EXPECT_EQ(fast.pair, plain.pair) << "pose " << i;
        if (fast.distance != plain.distance || fast.pair != plain.pair)
            break;
        ++ok;
    }
    return ok;
}

}  // namespace throwkit::test
