// throwkit::walking -- foot timelines and contact phases from a sequence of swings (internal).
#include "timeline.hpp"

namespace throwkit::walking::detail
{

/// Foot timelines and contact phases for a sequence of supports and landings with the given single-support
/// start times.
void buildTimelines(const FootstepPlan& footholds, const std::vector<double>& swingBegin, double singleSupport,
                    double duration, double stepHeight, std::vector<FootInterval>& left,
                    std::vector<FootInterval>& right, std::vector<PhaseInterval>& phases)
{
    Footstep current[2] = {footholds.stanceLeft, footholds.stanceRight};
    int currentStep[2] = {-1, -1};
    double since[2] = {0.0, 0.0};
    std::vector<FootInterval>* timeline[2] = {&left, &right};
    const std::size_t n = footholds.steps.size();
    double phaseTime = 0.0;
    for (std::size_t j = 0; j < n; ++j)
    {
        const Footstep& landing = footholds.steps[j];
        const int s = landing.side == Side::Left ? 0 : 1;
        const double t0 = swingBegin[j];
        const double t1 = t0 + singleSupport;
        if (t0 > since[s])
        {
            FootInterval stand;
            stand.begin = since[s];
            stand.end = t0;
            stand.from = current[s];
            stand.to = current[s];
            stand.step = currentStep[s];
            timeline[s]->push_back(stand);
        }
        FootInterval swing;
        swing.begin = t0;
        swing.end = t1;
        swing.swing = true;
        swing.from = current[s];
        swing.to = landing;
        swing.height = stepHeight;
        swing.step = static_cast<int>(j);
        timeline[s]->push_back(swing);
        current[s] = landing;
        currentStep[s] = static_cast<int>(j);
        since[s] = t1;

        if (t0 > phaseTime)
        {
            phases.push_back({ContactPhase::Double, phaseTime, t0, -1});
        }
        phases.push_back({singleSupportOn(opposite(landing.side)), t0, t1, static_cast<int>(j)});
        phaseTime = t1;
    }
    for (int s = 0; s < 2; ++s)
    {
        FootInterval stand;
        stand.begin = since[s];
        stand.end = duration;
        stand.from = current[s];
        stand.to = current[s];
        stand.step = currentStep[s];
        timeline[s]->push_back(stand);
    }
    phases.push_back({ContactPhase::Double, phaseTime, duration, -1});
}

}  // namespace throwkit::walking::detail
