#include <throwkit/planners/setup.hpp>

#include <throwkit/robots/errors.hpp>
#include <throwkit/robots/kinematics.hpp>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace throwkit::planners
{
namespace
{

/// Collision check of group values, the rest of the configuration fixed.
class GroupChecker
{
public:
    GroupChecker(const robots::Model& model, const collision::CollisionModel& cm, const std::vector<int>& group,
                 const Eigen::VectorXd& fullQ)
        : model_(model), cm_(cm), group_(group), q_(fullQ), kin_(model), cd_(cm)
    {
    }
    bool valid(const double* values)
    {
        for (size_t k = 0; k < group_.size(); ++k)
            q_[group_[k]] = values[k];
        robots::forwardKinematics(model_, kin_, q_);
        return collision::check(cm_, cd_, kin_) == collision::Verdict::Free;
    }
    bool valid(const Eigen::VectorXd& g) { return valid(g.data()); }
    bool motion(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution)
    {
        const double len = (b - a).cwiseAbs().maxCoeff();
        const int steps = std::max(1, static_cast<int>(std::ceil(len / resolution)));
        Eigen::VectorXd x(a.size());
        for (int i = 0; i <= steps; ++i)
        {
            x = a + (b - a) * (static_cast<double>(i) / steps);
            if (!valid(x))
                return false;
        }
        return true;
    }

private:
    const robots::Model& model_;
    const collision::CollisionModel& cm_;
    std::vector<int> group_;
    Eigen::VectorXd q_;
    robots::Data kin_;
    collision::CollisionData cd_;
};

/// Uniform sampler with its own seeded engine, so plans do not depend on OMPL's process-wide seed.
class SeededSampler : public ob::StateSampler
{
public:
    SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), engine_(seed) {}
    void sampleUniform(ob::State* state) override
    {
        auto* s = state->as<ob::RealVectorStateSpace::StateType>();
        const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
        for (size_t k = 0; k < b.low.size(); ++k)
            s->values[k] = b.low[k] + (b.high[k] - b.low[k]) * unit();
    }
    void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override
    {
        auto* s = state->as<ob::RealVectorStateSpace::StateType>();
        const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
        const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
        for (size_t k = 0; k < b.low.size(); ++k)
            s->values[k] = std::clamp(n->values[k] + distance * (2 * unit() - 1), b.low[k], b.high[k]);
    }
    void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override
    {
        sampleUniformNear(state, mean, stdDev);
    }

private:
    double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    std::mt19937_64 engine_;
};

}  // namespace

bool motionValid(const robots::Model& model, const collision::CollisionModel& cm, const std::vector<int>& group,
                 const Eigen::VectorXd& fullQ, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                 double resolution)
{
    GroupChecker checker(model, cm, group, fullQ);
    return checker.motion(from, to, resolution);
}

ConnectResult connect(const robots::Model& model, const collision::CollisionModel& cm, const std::vector<int>& group,
                      const Eigen::VectorXd& fullQ, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                      const ConnectOptions& options)
{
    const auto t0 = std::chrono::steady_clock::now();
    ConnectResult out;
    GroupChecker checker(model, cm, group, fullQ);
    if (!checker.valid(from))
        throw InfeasibleError("setup: the start configuration is in collision");
    if (!checker.valid(to))
        throw InfeasibleError("setup: the goal configuration is in collision");
    if (checker.motion(from, to, options.resolution))
    {
        out.waypoints = {from, to};
        out.direct = true;
        out.planningMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return out;
    }

    const unsigned n = static_cast<unsigned>(group.size());
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    ob::RealVectorBounds bounds(n);
    for (unsigned k = 0; k < n; ++k)
    {
        bounds.setLow(k, std::max(model.lowerLimits[group[k]], -2 * M_PI));
        bounds.setHigh(k, std::min(model.upperLimits[group[k]], 2 * M_PI));
    }
    space->setBounds(bounds);
    const std::uint64_t seed = options.seed;
    space->setStateSamplerAllocator(
        [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([&checker, n](const ob::State* s) {
        return checker.valid(s->as<ob::RealVectorStateSpace::StateType>()->values);
    });
    // OMPL's resolution is a fraction of the space's extent; convert our joint-space step.
    si->setStateValidityCheckingResolution(std::min(0.5, options.resolution / space->getMaximumExtent()));
    si->setup();
    ob::ScopedState<> start(space), goal(space);
    for (unsigned k = 0; k < n; ++k)
    {
        start[k] = from[k];
        goal[k] = to[k];
    }
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<og::RRTConnect>(si);
    planner->setProblemDefinition(pdef);
    planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();  // calls setup(); GNAT pivots are random
    const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(options.timeLimit));
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
        throw InfeasibleError("setup: OMPL RRTConnect found no collision-free path within " +
                              std::to_string(options.timeLimit) + " s");
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    out.plannerStates = static_cast<int>(data.numVertices());
    const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Eigen::VectorXd> raw;
    for (size_t i = 0; i < path.getStateCount(); ++i)
    {
        Eigen::VectorXd v(n);
        const auto* s = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
        for (unsigned k = 0; k < n; ++k)
            v[k] = s->values[k];
        raw.push_back(v);
    }
    raw.front() = from;
    raw.back() = to;
    // Greedy shortcut: from each kept vertex jump to the farthest vertex reachable in a straight valid motion.
    out.waypoints.push_back(raw.front());
    size_t i = 0;
    while (i + 1 < raw.size())
    {
        size_t j = raw.size() - 1;
        while (j > i + 1 && !checker.motion(raw[i], raw[j], options.resolution))
            --j;
        out.waypoints.push_back(raw[j]);
        i = j;
    }
    out.planningMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

PathTiming::PathTiming(const std::vector<Eigen::VectorXd>& waypoints, const JointLimits& limits)
    : waypoints_(waypoints)
{
    for (size_t i = 0; i + 1 < waypoints_.size(); ++i)
    {
        const Eigen::VectorXd d = (waypoints_[i + 1] - waypoints_[i]).cwiseAbs();
        // Along s in [0, 1] joint k moves d_k s: s-limits are the tightest joint limit divided by d_k.
        double v = INFINITY, a = INFINITY, j = INFINITY;
        for (Eigen::Index k = 0; k < d.size(); ++k)
            if (d[k] > 1e-12)
            {
                v = std::min(v, limits.velocity[k] / d[k]);
                a = std::min(a, limits.acceleration[k] / d[k]);
                j = std::min(j, limits.jerk[k] / d[k]);
            }
        start_.push_back(total_);
        if (!std::isfinite(v))
        {
            segments_.emplace_back();  // a zero-length segment
            continue;
        }
        segments_.emplace_back(JerkProfile::restToRest(1.0, v, a, j));
        total_ += segments_.back().duration();
    }
}

Eigen::VectorXd PathTiming::at(double t) const
{
    if (segments_.empty())
        return waypoints_.front();
    t = std::clamp(t, 0.0, total_);
    size_t k = static_cast<size_t>(std::upper_bound(start_.begin(), start_.end(), t) - start_.begin());
    k = k == 0 ? 0 : k - 1;
    // Skip zero-length segments ending at this time.
    const double s = segments_[k].duration() > 0 ? segments_[k].at(t - start_[k]).position : 1.0;
    return waypoints_[k] + std::clamp(s, 0.0, 1.0) * (waypoints_[k + 1] - waypoints_[k]);
}

void setOmplLogLevel(OmplLogLevel level)
{
    switch (level)
    {
    case OmplLogLevel::Debug: ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG); break;
    case OmplLogLevel::Info: ompl::msg::setLogLevel(ompl::msg::LOG_INFO); break;
    case OmplLogLevel::Warn: ompl::msg::setLogLevel(ompl::msg::LOG_WARN); break;
    case OmplLogLevel::Error: ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); break;
    case OmplLogLevel::None: ompl::msg::setLogLevel(ompl::msg::LOG_NONE); break;
    }
}

}  // namespace throwkit::planners
