// throwkit::planners -- the highest release speed a planner reaches in a direction with every check true.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace throwkit::planners
{

/// Which degrees of freedom a throw may use (`throw max-speed --mode`, docs/interfaces.md).
enum class ThrowMode
{
    Arm,        ///< the right arm alone (SRDF group right_arm), fixed stance
    WaistArm,   ///< waist and right arm (right_arm_waist, the paper's group), fixed stance
    WholeBody,  ///< waist and arm on a leaning pelvis with the legs solved by the stance (planWholeBodyThrow)
};
const char* toString(ThrowMode mode);  ///< "arm", "waist_arm", "whole_body"

struct MaxSpeedOptions
{
    double start = 3.0;        ///< first speed tried [m/s]
    double ceiling = 14.0;     ///< never try above [m/s]
    double floor = 0.5;        ///< below this, report 0 [m/s]
    double resolution = 0.05;  ///< bisection stops when the bracket is this narrow [m/s]
};

struct MaxSpeedResult
{
    double speed = 0.0;        ///< highest speed planned with every check true [m/s] (0: none)
    double failedSpeed = 0.0;  ///< lowest speed that failed [m/s] (0: none failed below the ceiling)
    std::string bindingLimit;  ///< why failedSpeed failed (which joint's velocity or torque, or balance)
    std::vector<std::pair<double, bool>> tried;  ///< (speed, planned) in the order tried
};

/// Bracket and bisect: `plan(speed)` returns normally when a throw at that speed passes every check and throws
/// InfeasibleError (message: the limit that binds) when it does not. Assumes feasibility is monotone in the speed,
/// which a randomized planner only approximates: the result is the highest speed planned on the way.
MaxSpeedResult searchMaxSpeed(const std::function<void(double)>& plan, const MaxSpeedOptions& options = {});

/// The binding limit in a planner's InfeasibleError message: the "best found: peak <limit> at" part when present
/// (planThrow), else the part after the last ": " of a whole-body check failure, else the message.
std::string bindingLimitFromMessage(const std::string& message);

}  // namespace throwkit::planners
